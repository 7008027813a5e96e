#!/usr/bin/env bash
# End-to-end checks of the `medea` program as a user runs it: exit codes, messages, outputs.
#   tests/cli/run_cli_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh


run --help
check "medea --help exits 0" code_is 0
check "medea --help names run" stdout_has "run"

run run --help
check "medea run --help exits 0" code_is 0
check "medea run --help describes --set" stdout_has "--set"

# Help texts name values plainly (N, TEXT, the choices), never CLI11's types ("UINT:UINT=1").
noisy=""
for sub in run dump verify diff genealogy battle view frame export columns consensus genomes \
           sweep "sweep status" collect plot; do
  "$medea" $sub --help 2> /dev/null | grep -qE "UINT|INT:|FLOAT|\[[0-9.-]+ - [0-9.-]+\]" && noisy="$noisy $sub"
done
check "no help text shows CLI11's type names (noisy:$noisy)" test -z "$noisy"
run run --help
check "a default is shown in words" stdout_has "--seed N (default: 1)"
# On a terminal (script(1) gives the run one): --quiet keeps the progress line, --no-progress
# drops it.
script -qc "'$medea' run scenarios/two_suns.toml --generations 2 --set robots.count=10 --out '$tmp/tty' --quiet" \
  /dev/null > "$tmp/tty.out" 2>&1
check "--quiet on a terminal keeps the progress line" grep -q "s elapsed, about" "$tmp/tty.out"
check "--quiet on a terminal drops the lines per generation" bash -c "! grep -q '^gen ' '$tmp/tty.out'"
script -qc "'$medea' run scenarios/two_suns.toml --generations 2 --set robots.count=10 --out '$tmp/tty' --quiet --no-progress" \
  /dev/null > "$tmp/tty.out" 2>&1
check "--no-progress drops the progress line" bash -c "! grep -q 'elapsed' '$tmp/tty.out'"
run sweep status --help
check "medea sweep status has its own help" stdout_has "Usage: $medea sweep status [OPTIONS] dir"
run sweep status "$tmp/no-such-sweep"
check "medea sweep status of a directory that is not a sweep's exits 2" code_is 2

run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --out "$tmp/ok" --quiet
check "a short run exits 0" code_is 0
check "a short run counts its robot-steps: 3 x 400 steps x 20 robots" stdout_has ": 24000 robot-steps in"
run run scenarios/two_suns.toml --generations 2 --set robots.count=10 --out "$tmp/header"
check "the lines per generation start with a header naming their columns" \
  test "$(head -1 "$tmp/stdout" | cut -d';' -f1)" = "gen: generation"
check "then one line per generation" test "$(grep -c '^gen  ' "$tmp/stdout")" = 2
check "a short run writes indicators.csv with a header and 3 rows" \
  test "$(wc -l < "$tmp/ok/indicators.csv")" = 4
check "a short run writes the canonical scenario" grep -q 'count = 20' "$tmp/ok/scenario.toml"
check "a surviving run's outcome.csv says survived" grep -q '^survived,' "$tmp/ok/outcome.csv"

run run scenarios/two_suns.toml --generations 10 --set robots.count=10 --set medea.radio_radius=16 \
  --set run.stop_at_extinction=true --out "$tmp/extinct" --quiet
check "a run that dies out exits 0" code_is 0
check "a run that dies out says when" stdout_has "outcome: extinct at step"
check "outcome.csv records the extinction" grep -q '^extinct,[0-9]*,[0-9]*,0,' "$tmp/extinct/outcome.csv"
check "a run stopped at extinction has fewer rows than generations" \
  test "$(wc -l < "$tmp/extinct/indicators.csv")" -lt 11
check "the summary line reports the speed" stdout_has "robot-steps/s"

# "Active at the end", two meanings under two names (README.md, "outcome.csv"): outcome.csv's
# robots_with_genome_at_end is the last checkpoint's active_robots, the last indicators row's
# active_robots is what the run prints as active in the last generation.
run run scenarios/commons.toml --generations 3 --seed 2 --out "$tmp/commons"
check "a commons run exits 0" code_is 0
check "outcome.csv names its count robots_with_genome_at_end" \
  grep -q '^outcome,extinction_time,extinction_generation,robots_with_genome_at_end,end_time$' \
  "$tmp/commons/outcome.csv"
at_end=$(tail -1 "$tmp/commons/outcome.csv" | cut -d, -f4)
last_checkpoint=$("$medea" dump --kinds checkpoint "$tmp/commons/run.mlog" | tail -1 | sed 's/.*active_robots=//')
last_row=$(tail -1 "$tmp/commons/indicators.csv" | cut -d, -f3)
check "robots_with_genome_at_end is the last checkpoint's active_robots" \
  test -n "$at_end" -a "$at_end" = "$last_checkpoint"
check "the run prints both counts at the end" \
  stdout_has "robots carry a genome at the end ($last_row active in the last generation)"
check "the energy budget columns, then the (1+1) ones, close the indicators header" \
  grep -q ',area_covered,energy_from_harvests,energy_from_revivals,champion_fitness_mean,champion_fitness_best,challenger_fitness_mean,distinct_champions$' "$tmp/commons/indicators.csv"

run run scenarios/two_suns.toml --generations 2 --set robots.count=20 --out "$tmp/again" --quiet
check "the same seed gives identical indicators" \
  cmp -s <(head -3 "$tmp/ok/indicators.csv") "$tmp/again/indicators.csv"

run run scenarios/two_suns.toml --generations 1 --set robots.count=20 --out "$tmp/lines"
check "a run prints one line per generation" stdout_has "gen     0  active"

run run scenarios/no_such_file.toml --out "$tmp/missing"
check "a missing scenario exits 2" code_is 2
check "a missing scenario names the file" stderr_has "scenarios/no_such_file.toml"
check "a missing scenario writes nothing" test ! -e "$tmp/missing"

printf '[medea]\nradio_radius = -3\n' > "$tmp/bad.toml"
run run "$tmp/bad.toml" --out "$tmp/bad"
check "an out-of-range value exits 2" code_is 2
check "an out-of-range value names file, line and key" stderr_has "bad.toml:2: medea.radio_radius"
check "a bad scenario writes nothing" test ! -e "$tmp/bad"

run run scenarios/two_suns.toml --set medea.radios=3 --out "$tmp/badset"
check "an unknown --set key exits 2" code_is 2
check "an unknown --set key is named" stderr_has "medea.radios"

# A check across two keys names the one given with --set, not the file's other key.
run run scenarios/two_suns.toml --set medea.sigma_min=0.2 --out "$tmp/sigmaset" -q --no-log
check "a --set sigma_min above sigma_initial exits 2" code_is 2
check "a --set sigma_min above sigma_initial is named as the --set" \
  test "$(cat "$tmp/stderr")" = "medea run: --set: medea.sigma_min: expected a number <= medea.sigma_initial (0.1), got 0.2"
check "a --set sigma_min above sigma_initial writes nothing" test ! -e "$tmp/sigmaset"
run run scenarios/two_suns.toml --set medea.sigma_initial=0.6 --out "$tmp/sigmaset" -q --no-log
check "a --set sigma_initial above sigma_max is named as the --set" \
  test "$(cat "$tmp/stderr")" = "medea run: --set: medea.sigma_initial: expected a number <= medea.sigma_max (0.5), got 0.6"
run run scenarios/free_run_then_energy.toml --generations 50 --out "$tmp/freeshort" -q --no-log
check "--generations below energy.from_generation exits 2" code_is 2
check "--generations below energy.from_generation is named as the flag given" \
  test "$(cat "$tmp/stderr")" = "medea run: --generations: expected an integer > energy.from_generation (75), got 50"

run run scenarios/two_suns.toml --seed notanumber
check "a bad flag value exits 2" code_is 2

run run scenarios/two_suns.toml --seed -1 --out "$tmp/negative"
check "a negative seed exits 2" code_is 2
check "a negative seed is named" stderr_has "expected an integer from 0 to 18446744073709551615, got -1"

# Integers one past their type's range are refused, not clamped to its largest value.
run run scenarios/two_suns.toml --seed 18446744073709551616 --out "$tmp/seed64"
check "--seed 2^64 exits 2" code_is 2
check "--seed 2^64 is named" stderr_has "--seed: expected an integer from 0 to 18446744073709551615, got 18446744073709551616"
check "--seed 2^64 writes nothing" test ! -e "$tmp/seed64"
run run scenarios/two_suns.toml --generations 4294967296 --out "$tmp/gen32"
check "--generations 2^32 exits 2" code_is 2
check "--generations 2^32 is named" stderr_has "--generations: expected an integer from 0 to 4294967295"
run run scenarios/two_suns.toml --generations 0 --out "$tmp/gen0" -q
check "--generations 0 exits 2" code_is 2
check "--generations 0 is named as the flag given, not as a --set" \
  test "$(cat "$tmp/stderr")" = "medea run: --generations: expected an integer >= 1, got 0"
check "--generations 0 writes nothing" test ! -e "$tmp/gen0"

# A large arena inside the documented range (world.width and height up to 1e6) runs: the area
# covered is kept per lifetime, not over the arena, and the neighbour indexes follow the robots,
# so nothing grows with the arena but the static grids. (Short lifetimes keep the verifies brief.)
for side in 300000 1000000; do
  run run scenarios/two_suns.toml -q --generations 1 --set robots.count=4 --set medea.lifetime=20 \
      --set world.width=$side --set world.height=$side --out "$tmp/arena$side"
  check "a $side x $side arena runs" code_is 0
  check "a $side x $side arena writes its outcome" test -s "$tmp/arena$side/outcome.csv"
  run verify "$tmp/arena$side/run.mlog"
  check "a $side x $side arena's log verifies" code_is 0
done
# A step in a sparse arena costs what its robots cost, not what its cells do: 4,000 steps of 4
# robots in 1e6 x 1e6 px (one lifetime, so that they all keep moving) take well under a second
# of CPU, under the sanitizers too (a step that passed over the grids' 4e6 cells made them
# about 7 s in the Release build).
sparse_cpu=$( { TIMEFORMAT='%U %S'; time "$medea" run scenarios/two_suns.toml -q --no-log \
    --generations 1 --set medea.lifetime=4000 --set robots.count=4 --set world.width=1000000 \
    --set world.height=1000000 --out "$tmp/sparse" > /dev/null 2>&1; } 2>&1 )
check "a sparse 1e6 x 1e6 arena runs 4,000 steps" test -s "$tmp/sparse/outcome.csv"
check "a sparse 1e6 x 1e6 arena's 4,000 steps take under 3 s of CPU (user, sys: $sparse_cpu)" \
  awk -v t="$sparse_cpu" 'BEGIN { split(t, a, " "); exit !(a[1] + a[2] < 3) }'
run run scenarios/commons.toml -q --generations 1 --set medea.lifetime=2 \
    --set world.width=700000 --set world.height=700000 --out "$tmp/commons700k"
check "commons at 700000 x 700000 runs" code_is 0
run verify "$tmp/commons700k/run.mlog"
check "commons at 700000 x 700000 verifies" code_is 0

# The event log and the replayer: run.mlog, dump, verify, diff (docs/replay.md).
check "a run writes run.mlog by default" test -s "$tmp/ok/run.mlog"
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --out "$tmp/ok" --quiet
check "the summary line names the log" stdout_has "run.mlog"
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --out "$tmp/nolog" --quiet --no-log
check "--no-log exits 0" code_is 0
check "--no-log writes no run.mlog" test ! -e "$tmp/nolog/run.mlog"
check "--no-log still writes indicators.csv" test -s "$tmp/nolog/indicators.csv"
cp "$tmp/ok/run.mlog" "$tmp/nolog/run.mlog"
run run scenarios/two_suns.toml --generations 1 --set robots.count=20 --out "$tmp/nolog" --quiet --no-log
check "--no-log removes a stale run.mlog of an earlier run" test ! -e "$tmp/nolog/run.mlog"
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --out "$tmp/same" --quiet
check "the same run gives a byte-identical log" cmp -s "$tmp/ok/run.mlog" "$tmp/same/run.mlog"

# Two whole frames swapped (each intact, the trailer kept): time would run backwards in dump;
# every command refuses the log (docs/log_format.md, "Frames").
python3 - "$tmp/ok/run.mlog" "$tmp/swapped.mlog" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
pos = 20 + struct.unpack_from("<I", data, 12)[0]
frames = []
while pos < len(data):
    size = 40 + struct.unpack_from("<I", data, pos + 4)[0]
    frames.append((pos, size))
    pos += size
(a, sa), (b, sb) = frames[1], frames[2]
open(sys.argv[2], "wb").write(data[:a] + data[b:b + sb] + data[a:a + sa] + data[b + sb:])
PY
run dump "$tmp/swapped.mlog"
check "dump of a log with two frames swapped exits 2" code_is 2
check "dump says the frames are out of order" stderr_has "frames out of order"
run verify "$tmp/swapped.mlog"
check "verify of a log with two frames swapped fails" test "$(cat "$tmp/code")" != 0
run genealogy "$tmp/swapped.mlog"
check "genealogy of a log with two frames swapped exits 2" code_is 2

run dump --header "$tmp/ok/run.mlog"
check "dump exits 0" code_is 0
check "dump --header prints the seed" stdout_has "# seed: 1"
check "dump --header prints the canonical scenario" stdout_has "#   count = 20"
check "dump prints one line per event" stdout_has "t=0 birth robot=0 genome=0 parent=none"
run dump --kinds checkpoint "$tmp/ok/run.mlog"
check "dump --kinds checkpoint prints the 3 checkpoints only" test "$(wc -l < "$tmp/stdout")" = 3
run dump --kinds checkpoint --from 400001 --to 800000 "$tmp/ok/run.mlog"
check "dump --from/--to keeps the times asked for" test "$(cat "$tmp/stdout")" = \
  "$(sed -n 2p <("$medea" dump --kinds checkpoint "$tmp/ok/run.mlog"))"
run dump --kinds birth,bogus "$tmp/ok/run.mlog"
check "dump with an unknown kind exits 2" code_is 2
check "dump with an unknown kind names it and lists the kinds" \
  stderr_has '"bogus"; the kinds are: birth, reception'
for kinds in "" "checkpoint," ",checkpoint"; do
  run dump --kinds "$kinds" "$tmp/ok/run.mlog"
  check "dump --kinds '$kinds' exits 2" code_is 2
  check "dump --kinds '$kinds' names the empty kind in one line" \
    test "$(grep -c 'medea dump: --kinds: unknown event kind ""' "$tmp/stderr")" = 1
done
run dump "$tmp/no_such.mlog"
check "dump of a missing log exits 2" code_is 2
check "dump of a missing log names it" stderr_has "no_such.mlog"
run dump scenarios/two_suns.toml
check "dump of a file that is not a log exits 2" code_is 2
check "dump of a file that is not a log says so" stderr_has "not a medea log"
head -c "$(( $(wc -c < "$tmp/ok/run.mlog") - 100 ))" "$tmp/ok/run.mlog" > "$tmp/cut.mlog"
run dump "$tmp/cut.mlog"
check "dump of a truncated log exits 0" code_is 0
check "dump of a truncated log says where it was cut" stderr_has "truncated at offset"

run verify "$tmp/ok/run.mlog"
check "verify of an untouched log exits 0" code_is 0
check "verify of an untouched log says identical" stdout_has "identical"
run verify "$tmp/ok/run.mlog" --set medea.alpha=0.5
check "verify with a perturbed alpha exits 1" code_is 1
check "verify names the first divergent event" stdout_has "first divergent event: #"
check "verify shows the differing field" stdout_has "sigma: log"
check "verify names the last checkpoint that agreed" stdout_has "last checkpoint that agreed"
run verify "$tmp/ok/run.mlog" --set medea.radios=3
check "verify with an unknown --set key exits 2" code_is 2
check "verify with an unknown --set key names it" stderr_has "medea.radios"
run verify "$tmp/cut.mlog"
check "verify of a truncated prefix exits 0" code_is 0
check "verify of a truncated prefix says so" stdout_has "truncated at offset"
cp "$tmp/ok/run.mlog" "$tmp/flip.mlog"
printf '\x5a' | dd of="$tmp/flip.mlog" bs=1 seek=3000 conv=notrunc 2> /dev/null
run verify "$tmp/flip.mlog"
check "verify of a damaged log exits 2" code_is 2
check "verify of a damaged log names the offset" stdout_has "corrupt at offset"

run diff "$tmp/ok/run.mlog" "$tmp/same/run.mlog"
check "diff of two identical runs exits 0" code_is 0
check "diff of two identical runs says identical" stdout_has "identical"
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --out "$tmp/seed2" --quiet --seed 2
run diff "$tmp/ok/run.mlog" "$tmp/seed2/run.mlog"
check "diff of two seeds exits 1" code_is 1
check "diff of two seeds names the seed" stdout_has "seed: 1 vs 2"
check "diff shows the first divergent event" stdout_has "first divergent event: #0 at t=0, birth"
check "diff shows active robots side by side" stdout_has "active robots at the checkpoints"
for count in -1 18446744073709551616 4294967296; do
  run diff "$tmp/ok/run.mlog" "$tmp/seed2/run.mlog" --checkpoints "$count"
  check "diff --checkpoints $count exits 2" code_is 2
  check "diff --checkpoints $count says the range" \
    stderr_has "--checkpoints: expected an integer from 0 to 4294967295, got $count"
done
run diff "$tmp/ok/run.mlog" "$tmp/no_such.mlog"
check "diff with a missing log exits 2" code_is 2
check "diff with a missing log names it" stderr_has "no_such.mlog"

report "cli"
