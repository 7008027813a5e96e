#!/usr/bin/env bash
# medea export's target (docs/performance.md, "medea export"): the SQLite export of a
# 1000-generation commons log of about 3 M events in at most 10 s. The log is commons, seed 1,
# with energy.initial = 800 (the shipped commons dies out within a few generations at most
# seeds; with this start it survives its 1000 generations: 2.9 M events, 118 MB). It is run
# once (about 80 s) and kept in BENCH_DIR for later calls.
#   bench/bench_export.sh PATH/TO/medea [BENCH_DIR] [RUNS]
# Times are CPU seconds (user + system), which other load on the machine does not inflate, and
# wall seconds beside them; the CSV export is timed too.
set -euo pipefail
medea=$(realpath "$1")
dir=${2:-/tmp/medea-export-bench}
runs=${3:-3}
cd "$(dirname "$0")/.."
mkdir -p "$dir"

timed() {  # timed LABEL CMD...: prints "LABEL: cpu C s, wall W s"
  local label=$1; shift
  /usr/bin/time -f '%U %S %e' -o "$dir/time" "$@" > "$dir/out" 2> "$dir/err" || {
    cat "$dir/err" >&2; exit 1; }
  read -r user sys wall < "$dir/time"
  echo "$label: cpu $(awk "BEGIN { printf \"%.2f\", $user + $sys }") s, wall $wall s"
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'); $(nproc) cores; load average" \
     "$(cut -d' ' -f1-3 /proc/loadavg)"
log="$dir/commons/run.mlog"
if [ ! -f "$dir/commons/outcome.csv" ]; then
  echo "== making the log: commons, seed 1, energy.initial=800, 1000 generations"
  "$medea" run scenarios/commons.toml --seed 1 --set energy.initial=800 --out "$dir/commons" \
    --quiet > /dev/null
fi
echo "log: $(stat -c %s "$log") bytes, $("$medea" dump "$log" | wc -l) events"
for i in $(seq "$runs"); do
  rm -f "$dir/run.sqlite"
  timed "export --out (SQLite) $i" "$medea" export "$log" --out "$dir/run.sqlite"
done
cat "$dir/out"
rm -rf "$dir/csv"
timed "export --csv" "$medea" export "$log" --csv "$dir/csv"
echo "database: $(stat -c %s "$dir/run.sqlite") bytes"
