#!/usr/bin/env bash
# The benchmark programs as a user runs them: a flag value that is not a number in its range is
# refused with exit status 2 and a message naming the flag (it used to run as 0, or abort), and
# bench_scale --rounds ends with each size's median over the rounds, its ratio to the first size
# and its fastest and slowest rounds, figures checked here against the rows it printed.
#   tests/bench/bench_programs_test.sh BENCH_DIR
set -u
dir=$1
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

expect_refused() {  # program flag value
  local message rc
  message=$("$dir/$1" "$2" "$3" 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 2 && $message == *"$2 takes"* ]] || fail "$1 $2 '$3': exit $rc, '$message'"
}

expect_refused bench_scale --min-cpu x
expect_refused bench_scale --min-cpu -1
expect_refused bench_scale --sizes 100,x
expect_refused bench_scale --sizes ''
expect_refused bench_scale --rounds 0
expect_refused bench_scale --seed 18446744073709551616
expect_refused bench_two_suns --steps 1e5
expect_refused bench_energy --generations -3
expect_refused bench_lists --generations 0
expect_refused bench_memory --robots many
expect_refused bench_one_plus_one --repeat 0
expect_refused bench_sensing --warm 1.5
expect_refused bench_log --level 99
expect_refused bench_snapshot --generations x

out=$("$dir/bench_scale" --sizes 100,200 --generations 1 --rounds 3 --min-cpu 0) ||
  fail "bench_scale --rounds 3 exited $?"
# The rows: robots, arena "W x H", robot-steps, then the CPU figure (field 6).
rows_100=$(awk '$1 == 100 && $3 == "x" {print $6}' <<<"$out" | sort -g | tr '\n' ' ')
rows_200=$(awk '$1 == 200 && $3 == "x" {print $6}' <<<"$out" | sort -g | tr '\n' ' ')
[[ $(wc -w <<<"$rows_100") -eq 3 && $(wc -w <<<"$rows_200") -eq 3 ]] ||
  fail "expected 3 rows per size, got '$rows_100' and '$rows_200'"
summary=$(sed -n '/^median over 3 round(s)/,$p' <<<"$out")
[[ -n $summary ]] || fail "no summary after the rounds"
median_100=$(awk '{print $2}' <<<"$rows_100")
median_200=$(awk '{print $2}' <<<"$rows_200")
fastest_100=$(awk '{print $1}' <<<"$rows_100")
slowest_100=$(awk '{print $3}' <<<"$rows_100")
grep -Eq "^ +100 +$median_100 +1\.00 +$fastest_100 +$slowest_100$" <<<"$summary" ||
  fail "100: '$summary'"
# The summary divides the unrounded medians: its ratio may differ from the printed ones' in the
# last digit.
fastest_200=$(awk '{print $1}' <<<"$rows_200")
slowest_200=$(awk '{print $3}' <<<"$rows_200")
ratio_200=$(awk '$1 == 200 && $2 == "'"$median_200"'" && $4 == "'"$fastest_200"'" &&
  $5 == "'"$slowest_200"'" {print $3}' <<<"$summary")
awk -v a="$median_100" -v b="$median_200" -v r="${ratio_200:-0}" \
  'BEGIN {d = r - b / a; exit !(d < 0.011 && d > -0.011)}' ||
  fail "200: median $median_200 against $median_100, ratio '$ratio_200': '$summary'"

if ((failures > 0)); then
  echo "$out"
  exit 1
fi
echo "bench programs: all checks passed"
