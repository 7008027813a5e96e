#!/usr/bin/env bash
# The replay page's targets (docs/viewer.md): for the full two_suns run (100 robots, 60,000
# steps, a frame every step) the page's size, `medea view`'s time against the run's own, the
# time to the first frame in headless Chromium, and frames per second while playing; then the
# frames per second of a page of 5,000 robots (two_suns at the same density, 2 generations).
#   bench/bench_view.sh PATH/TO/medea [PLAY_MS]
# Times are CPU seconds (user + system) of each command, which other load on the machine does
# not inflate, and wall seconds beside them. Needs viewer/node_modules (tools/install_deps.sh).
set -euo pipefail
medea=$(realpath "$1")
play_ms=${2:-5000}
cd "$(dirname "$0")/.."
root=$(pwd)
tmp=$(mktemp -d /tmp/medea-view-bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

# timed LABEL CMD...: runs CMD, prints "LABEL: cpu C s, wall W s", leaves C in $cpu.
timed() {
  local label=$1; shift
  /usr/bin/time -f '%U %S %e' -o "$tmp/time" "$@" > "$tmp/out" 2> "$tmp/err" || {
    cat "$tmp/err" >&2; exit 1; }
  read -r user sys wall < "$tmp/time"
  cpu=$(awk "BEGIN { printf \"%.2f\", $user + $sys }")
  echo "$label: cpu $cpu s, wall $wall s"
}

measure() {  # measure PAGE SCALE: first frame and fps in headless Chromium
  node "$root/viewer/tools/measure_page.mjs" "$1" --playwright "$root/viewer/node_modules/playwright-core" \
    --ms "$play_ms" ${2:+--scale "$2"}
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'); $(nproc) cores;" \
     "$(grep -o -w -E 'avx2|avx512f|avx512vl' /proc/cpuinfo | sort -u | tr '\n' ' ')"
echo "chromium: $(chromium --version 2>/dev/null)"

echo "== two_suns, 100 robots, 150 generations (60,000 steps), seed 1"
timed "medea run" "$medea" run scenarios/two_suns.toml --seed 1 --out "$tmp/two_suns" --quiet
run_cpu=$cpu
timed "medea view" "$medea" view "$tmp/two_suns/run.mlog" --out "$tmp/two_suns.html"
view_cpu=$cpu
cat "$tmp/out"
echo "view / run (cpu): $(awk "BEGIN { printf \"%.2f\", $view_cpu / $run_cpu }") (target <= 1.5)"
echo "page: $(stat -c %s "$tmp/two_suns.html") bytes (target <= 20,000,000)"
echo "browser (100 robots): $(measure "$tmp/two_suns.html" "")"

echo "== two_suns, 5,000 robots at the same density (7241 x 3748 px), 2 generations, seed 1"
"$medea" run scenarios/two_suns.toml --seed 1 --out "$tmp/big" --quiet --generations 2 \
  --set robots.count=5000 --set world.width=7241 --set world.height=3748 > /dev/null
timed "medea view" "$medea" view "$tmp/big/run.mlog" --out "$tmp/big.html"
cat "$tmp/out"
echo "browser (5,000 robots): $(measure "$tmp/big.html" "")"
