#!/usr/bin/env bash
# Golden files through the real CLI (golden/README.md): runs each golden scenario with `medea run`
# and compares, byte for byte, the log with golden/NAME.mlog, its dump with golden/NAME.dump.txt
# and its checkpoints with golden/NAME.digests.txt; checks that `medea verify` reproduces the
# stored log; and dumps the frozen logs of golden/format-*/ against their stored dumps.
#   tests/golden/run_golden.sh PATH/TO/medea [--keep DIR]
#   MEDEA_UPDATE_GOLDEN=1 tests/golden/run_golden.sh build/cli/medea    # re-bless
# --keep DIR leaves each run's output in DIR/NAME/ (tools/cross_build_check.sh compares them).
# Prints "golden: N passed, M failed"; exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
keep=""
if [ "${2:-}" = "--keep" ]; then keep=$(realpath -m "$3"); fi
cd "$(dirname "$0")/../.."
update=${MEDEA_UPDATE_GOLDEN:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out_root=${keep:-$tmp/runs}
mkdir -p "$out_root"
passed=0
failed=0

# The golden cases: NAME then the arguments of `medea run` (before --out).
cases=(
  "two_suns_20x10 scenarios/golden/two_suns_20x10.toml --seed 1"
  "two_suns_async_20x10 scenarios/golden/two_suns_async_20x10.toml --seed 7 --pose-every 100"
  "commons_30x8 scenarios/golden/commons_30x8.toml --seed 3"
  "free_run_30x6 scenarios/golden/free_run_30x6.toml --seed 2"
  "two_suns_real_4 scenarios/two_suns_real.toml --seed 1 --generations 4 --set sun.switch_every_generations=2"
  "two_suns_real_r10_4 scenarios/two_suns_real_r10.toml --seed 2 --generations 4 --set sun.switch_every_generations=2"
  "one_plus_one_online_4x40 scenarios/golden/one_plus_one_online_4x40.toml --seed 4"
  "one_plus_one_restart_4x40 scenarios/golden/one_plus_one_restart_4x40.toml --seed 4"
)

ok() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAILED: $*" >&2; }

# same PRODUCED GOLDEN: compares, or copies when re-blessing.
same() {
  if [ "$update" = 1 ]; then
    if ! cmp -s "$1" "$2"; then cp "$1" "$2" && echo "re-blessed $2"; fi
    ok
  elif [ ! -e "$2" ]; then
    fail "$2 is missing (bless it with MEDEA_UPDATE_GOLDEN=1 $0 PATH/TO/medea)"
  elif cmp -s "$1" "$2"; then
    ok
  else
    fail "$2 differs from this build's output: $(cmp "$1" "$2" 2>&1 | head -1)"
    diff "$2" "$1" 2>/dev/null | head -5 | cut -c1-200 >&2
  fi
}

for case in "${cases[@]}"; do
  read -r name args <<< "$case"
  dir="$out_root/$name"
  rm -rf "$dir"
  # shellcheck disable=SC2086  # args is a word list on purpose
  if ! "$medea" run $args --out "$dir" --quiet > "$tmp/stdout" 2> "$tmp/stderr"; then
    fail "$name: medea run $args failed: $(cat "$tmp/stderr")"
    continue
  fi
  "$medea" dump --header "$dir/run.mlog" > "$dir/dump.txt"
  "$medea" dump --kinds checkpoint "$dir/run.mlog" > "$dir/digests.txt"
  same "$dir/run.mlog" "golden/$name.mlog"
  same "$dir/dump.txt" "golden/$name.dump.txt"
  same "$dir/digests.txt" "golden/$name.digests.txt"
  if "$medea" verify "golden/$name.mlog" > "$tmp/verify" 2>&1; then
    ok
  else
    fail "medea verify golden/$name.mlog: $(head -3 "$tmp/verify")"
  fi
done

# Frozen logs: one per released format version, never re-blessed. They must keep loading, and
# dump as they did (golden/README.md says what to do when the text form grows a field).
for log in golden/format-*/*.mlog; do
  [ -e "$log" ] || continue
  expected=${log%.mlog}.dump.txt
  if ! "$medea" dump --header "$log" > "$tmp/frozen.txt" 2> "$tmp/stderr"; then
    fail "frozen log $log no longer loads: $(cat "$tmp/stderr")"
  elif cmp -s "$tmp/frozen.txt" "$expected"; then
    ok
  else
    fail "frozen log $log dumps differently from $expected (frozen logs are never re-blessed)"
    diff "$expected" "$tmp/frozen.txt" | head -5 | cut -c1-200 >&2
  fi
done

echo "golden: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
