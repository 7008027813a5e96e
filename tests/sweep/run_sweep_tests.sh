#!/usr/bin/env bash
# End-to-end checks of medea sweep, sweep status, collect and plot (docs/sweeps.md):
#   - a sweep killed with SIGKILL after some runs finished, then resumed, gives the same merged
#     tables as an uninterrupted sweep;
#   - a point with an invalid parameter is reported, the other points complete, exit non-zero;
#   - plots from a small collected table are valid PNG, SVG and PDF images of the expected size
#     (the paper style's too), the heat map of final positions included; their data files' n
#     match the tables; --where, --facet and --pool choose the runs, and an axis pooled
#     silently is refused.
#   tests/sweep/run_sweep_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
root=$(pwd)
tmp=$(mktemp -d /tmp/medea-sweep-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh

# A sweep of 8 runs (2 points x 4 seeds), each long enough (a few tenths of a second) to be
# killed between runs.
cat > "$tmp/resume.toml" <<TOML
scenario = "$root/scenarios/two_suns.toml"
out = "$tmp/resume"
generations = 12
[seeds]
count = 4
first = 1
[[axis]]
key = "robots.count"
values = [60, 80]
TOML

"$medea" sweep "$tmp/resume.toml" --out "$tmp/whole" --jobs 2 > "$tmp/whole.out" 2>&1
check "an uninterrupted sweep exits 0" test $? = 0
"$medea" collect "$tmp/whole" > /dev/null
check "collect of the uninterrupted sweep exits 0" test $? = 0

# Kill the sweep (SIGKILL: no clean-up at all) once two runs are complete.
"$medea" sweep "$tmp/resume.toml" --jobs 1 > "$tmp/killed.out" 2>&1 &
sweep_pid=$!
for _ in $(seq 1 400); do
  n=$(find "$tmp/resume/runs" -name outcome.csv 2> /dev/null | wc -l)
  [ "$n" -ge 2 ] && break
  sleep 0.05
done
{ kill -KILL "$sweep_pid"; wait "$sweep_pid"; } 2> /dev/null
complete_before=$(find "$tmp/resume/runs" -name outcome.csv | wc -l)
check "the sweep was killed before it finished" test "$complete_before" -lt 8
"$medea" sweep status "$tmp/resume" > "$tmp/status.out" 2>&1
check "status of a killed sweep exits 1" test $? = 1
check "status of a killed sweep counts missing runs" grep -q "missing" "$tmp/status.out"
"$medea" sweep "$tmp/resume.toml" --jobs 2 > "$tmp/resumed.out" 2>&1
check "the resumed sweep exits 0" test $? = 0
check "the resumed sweep skips the complete runs" grep -q "[1-9][0-9]* complete already" "$tmp/resumed.out"
"$medea" sweep status "$tmp/resume" > "$tmp/status.out" 2>&1
check "status after resuming: all done" grep -q "8 runs: 8 done, 0 running, 0 failed, 0 missing" "$tmp/status.out"
"$medea" collect "$tmp/resume" > /dev/null
check "killed and resumed: the same per-generation table" cmp -s "$tmp/whole/table.csv" "$tmp/resume/table.csv"
check "killed and resumed: the same summary" cmp -s "$tmp/whole/summary.csv" "$tmp/resume/summary.csv"
check "the table has a row per run and generation" test "$(wc -l < "$tmp/whole/table.csv")" = 97
check "the summary has a row per run" test "$(wc -l < "$tmp/whole/summary.csv")" = 9

# A base scenario changed after the runs: complete runs no longer describe the sweep, so a
# resume runs them again instead of merging old results.
cp "$root/scenarios/two_suns.toml" "$tmp/base.toml"
cat > "$tmp/stale.toml" <<TOML
scenario = "$tmp/base.toml"
out = "$tmp/stale"
generations = 2
[seeds]
count = 1
first = 1
[[axis]]
key = "robots.count"
values = [20]
TOML
"$medea" sweep "$tmp/stale.toml" --jobs 1 > /dev/null 2>&1
sed -i 's/^lifetime = 400/lifetime = 300/' "$tmp/base.toml"
"$medea" sweep "$tmp/stale.toml" --jobs 1 > "$tmp/stale.out" 2>&1
check "a run made from an older base scenario is run again" grep -q "running it again" "$tmp/stale.out"
check "and the new run has the new lifetime" grep -q "lifetime = 300" "$(find "$tmp/stale/runs" -name scenario.toml)"

# A run killed mid-way after its log got a snapshot goes on from that snapshot (medea run
# --resume), not from the start, and ends with the bytes of an uninterrupted run.
cat > "$tmp/snap.toml" <<TOML
scenario = "$root/scenarios/two_suns.toml"
out = "$tmp/snap"
generations = 150
[seeds]
count = 1
first = 4
[[axis]]
key = "run.snapshot_every"
values = [2]
[[axis]]
key = "robots.count"
values = [20]
TOML
"$medea" run scenarios/two_suns.toml --seed 4 --generations 150 --set run.snapshot_every=2 \
  --set robots.count=20 -q --out "$tmp/snap-whole" > /dev/null 2>&1
"$medea" sweep "$tmp/snap.toml" --jobs 1 > "$tmp/snap-killed.out" 2>&1 &
sweep_pid=$!
snap_log=""
for _ in $(seq 1 600); do  # until the run's log holds a few checkpoints, so a snapshot
  snap_log=$(find "$tmp/snap/runs" -name run.mlog 2> /dev/null | head -n 1)
  if [ -n "$snap_log" ] && [ "$("$medea" dump --kinds checkpoint "$snap_log" 2> /dev/null | wc -l)" -ge 4 ]; then
    break
  fi
  sleep 0.02
done
{ kill -KILL "$sweep_pid"; wait "$sweep_pid"; } 2> /dev/null
snap_dir=$(dirname "$snap_log")
check "the sweep was killed before its run finished" test ! -e "$snap_dir/outcome.csv"
"$medea" sweep "$tmp/snap.toml" --jobs 1 > "$tmp/snap-resumed.out" 2>&1
check "the sweep goes on after the kill (exit 0)" test $? = 0
check "the sweep says the run goes on from its snapshot" \
  grep -q "1 to run (1 from the snapshot a stopped run left)" "$tmp/snap-resumed.out"
for f in run.mlog indicators.csv outcome.csv; do
  check "resumed from the snapshot: $f is the uninterrupted run's" cmp -s "$tmp/snap-whole/$f" "$snap_dir/$f"
done

# A run is complete only when its process exited 0, its log has its trailer, and its header
# matches the run: files that look complete are not enough. Damage a copy of the whole sweep.
cp -r "$tmp/whole" "$tmp/damaged"
runs_dirs=($(find "$tmp/damaged/runs" -mindepth 2 -maxdepth 2 -type d | sort))
echo "signal 11" > "${runs_dirs[0]}/exit"  # killed by a signal once its files were written
"$medea" sweep status "$tmp/damaged" > "$tmp/damaged.status" 2>&1
check "status: a run killed by a signal is failed, not done" \
  grep -q "8 runs: 7 done, 0 running, 1 failed, 0 missing" "$tmp/damaged.status"
check "status: the failed run's signal is named" grep -q "signal 11" "$tmp/damaged.status"
"$medea" collect "$tmp/damaged" > /dev/null 2> "$tmp/damaged.collect"
check "collect leaves a run killed by a signal out" \
  grep -q "1 of 8 runs are not complete" "$tmp/damaged.collect"
check "the collected table lacks its rows" test "$(wc -l < "$tmp/damaged/table.csv")" = 85
"$medea" sweep "$tmp/resume.toml" --out "$tmp/damaged" --jobs 2 > "$tmp/damaged.rerun" 2>&1
check "a resumed sweep runs a run killed by a signal again" \
  grep -q "7 complete already, 1 to run" "$tmp/damaged.rerun"
"$medea" collect "$tmp/damaged" > /dev/null 2>&1
check "re-run, the tables are the uninterrupted sweep's" cmp -s "$tmp/whole/table.csv" "$tmp/damaged/table.csv"

# Logs swapped between two seeds: complete files, the wrong header.
mv "${runs_dirs[0]}/run.mlog" "$tmp/swap.mlog"
mv "${runs_dirs[1]}/run.mlog" "${runs_dirs[0]}/run.mlog"
mv "$tmp/swap.mlog" "${runs_dirs[1]}/run.mlog"
"$medea" sweep status "$tmp/damaged" > "$tmp/damaged.status" 2>&1
check "status: runs whose logs are another seed's are not done" \
  grep -q "8 runs: 6 done, 0 running, 2 failed, 0 missing" "$tmp/damaged.status"
check "status says whose seed the log is" grep -q "its log is of seed" "$tmp/damaged.status"
"$medea" sweep "$tmp/resume.toml" --out "$tmp/damaged" --jobs 2 > /dev/null 2>&1

# A table that lost its last row: collect refuses, naming the file.
sed -i '$ d' "${runs_dirs[2]}/indicators.csv"
"$medea" collect "$tmp/damaged" > /dev/null 2> "$tmp/damaged.collect"
check "collect of a run whose table lacks its last row exits 1" test $? = 1
check "collect names the short table" \
  grep -q "${runs_dirs[2]}/indicators.csv: 11 rows, but the run ended at time 4800000" "$tmp/damaged.collect"
sed -i '2 d' "${runs_dirs[2]}/indicators.csv"
"$medea" collect "$tmp/damaged" > /dev/null 2> "$tmp/damaged.collect"
check "collect names a row lost in the middle" \
  grep -q "indicators.csv:2: expected the row of generation 0, ending at" "$tmp/damaged.collect"

# A dead run shown as running: a zombie (ended, not reaped) keeps its pid and kill -0 succeeds
# on it; a pid taken by another process is alive but is not the run.
rm -f "${runs_dirs[3]}/exit" "${runs_dirs[3]}/outcome.csv"
python3 -c 'import os, sys, time
pid = os.fork()
if pid == 0: os._exit(0)
print(pid, flush=True)
time.sleep(30)' > "$tmp/zombie.pid" &
zombie_parent=$!
for _ in $(seq 1 100); do [ -s "$tmp/zombie.pid" ] && break; sleep 0.05; done
zombie=$(cat "$tmp/zombie.pid")
sleep 0.2
check "the test made a zombie" grep -q '^Z' <(awk '{print $3}' /proc/$zombie/stat 2> /dev/null)
echo "$(hostname) $zombie" > "${runs_dirs[3]}/started"
"$medea" sweep status "$tmp/damaged" > "$tmp/damaged.status" 2>&1
check "status: a zombie run is missing, not running" \
  grep -q "8 runs: 7 done, 0 running, 0 failed, 1 missing" "$tmp/damaged.status"
kill "$zombie_parent" 2> /dev/null; wait "$zombie_parent" 2> /dev/null
sleep 30 &
other=$!
echo "$(hostname) $other" > "${runs_dirs[3]}/started"
"$medea" sweep status "$tmp/damaged" > "$tmp/damaged.status" 2>&1
check "status: a pid taken by another process is not the run" \
  grep -q "8 runs: 7 done, 0 running, 0 failed, 1 missing" "$tmp/damaged.status"
kill "$other"; wait "$other" 2> /dev/null

# A sweep in which one point has a negative radio radius.
cat > "$tmp/bad.toml" <<TOML
scenario = "$root/scenarios/two_suns.toml"
out = "$tmp/bad"
generations = 3
[seeds]
list = [1, 2]
[[axis]]
key = "robots.count"
values = [20]
[[axis]]
key = "medea.radio_radius"
values = [32.0, -1.0]
TOML
"$medea" sweep "$tmp/bad.toml" > "$tmp/bad.out" 2> "$tmp/bad.err"
check "a sweep with a failing point exits 1" test $? = 1
check "the failing point is reported with its parameters" \
  grep -q "failed (point 1: robots.count=20,medea.radio_radius=-1.0, seed 1)" "$tmp/bad.err"
check "the report gives the run's error" grep -q "medea.radio_radius: expected a number in \[0, 2000000\], got -1" "$tmp/bad.err"
check "the report gives the stderr file" grep -q "stderr: .*seed-2/stderr.log" "$tmp/bad.err"
check "the other point completed" \
  test "$(find "$tmp/bad/runs" -path '*radio_radius=32.0*' -name outcome.csv | wc -l)" = 2
"$medea" sweep status "$tmp/bad" > "$tmp/status.out"
check "status counts the failed runs" grep -q "4 runs: 2 done, 0 running, 2 failed, 0 missing" "$tmp/status.out"
"$medea" collect "$tmp/bad" > /dev/null 2> "$tmp/collect.err"
check "collect leaves the failed runs out and says so" grep -q "2 of 4 runs are not complete" "$tmp/collect.err"

# A sweep file copied away from its scenarios names the path it resolved; a relative out is
# printed resolved before anything runs.
mkdir -p "$tmp/copied"
cp sweeps/tiny.toml "$tmp/copied/"
(cd "$tmp" && "$medea" sweep copied/tiny.toml > "$tmp/copied.out" 2> "$tmp/copied.err")
check "a copied sweep file whose scenario is missing exits 2" test $? = 2
check "it names the scenario as written and as resolved" grep -qF \
  "copied/tiny.toml: scenario: \"../scenarios/two_suns.toml\" (relative to the sweep file) is $tmp/scenarios/two_suns.toml: cannot open" "$tmp/copied.err"
check "and runs nothing" test ! -e "$tmp/out"
check "the output directory is printed resolved, first" \
  test "$(head -1 "$tmp/whole.out")" = "sweep: output directory $tmp/whole (--out $tmp/whole)"
check "out from the sweep file is printed resolved, with where it came from" \
  grep -qF "sweep: output directory $tmp/resume (out = \"$tmp/resume\" in $tmp/resume.toml)" "$tmp/resumed.out"

# --tasks alone would run every run: it needs --task or --slurm.
"$medea" sweep "$tmp/resume.toml" --out "$tmp/tasks" --tasks 3 > /dev/null 2> "$tmp/tasks.err"
check "--tasks without --task or --slurm exits 2" test $? = 2
check "--tasks without --task or --slurm says what it needs" \
  grep -qF "medea sweep: --tasks K needs --task I (run one slice) or --slurm" "$tmp/tasks.err"
check "--tasks without --task or --slurm runs nothing" test ! -e "$tmp/tasks"

# The job array's options alone would be ignored by a local sweep running every run.
for option in "--partition P" "--time 01:00:00" "--cpus 2" "--max-running 3" "--setup true" \
              "--dry-run"; do
  flag=${option%% *}
  "$medea" sweep "$tmp/resume.toml" --out "$tmp/noslurm" $option > /dev/null 2> "$tmp/noslurm.err"
  check "$flag without --slurm exits 2" test $? = 2
  check "$flag without --slurm says it needs --slurm, in one line" \
    test "$(cat "$tmp/noslurm.err")" = "medea sweep: $flag needs --slurm (it is an option of the SLURM job array)"
  check "$flag without --slurm runs nothing" test ! -e "$tmp/noslurm"
done
"$medea" sweep "$tmp/resume.toml" --out "$tmp/cpus" --slurm --dry-run --cpus 1025 > /dev/null 2>&1
check "--cpus 1025 with --slurm is still refused" test $? = 2
"$medea" sweep "$tmp/resume.toml" --out "$tmp/cpus" --slurm --dry-run --cpus 1024 --partition P \
  --time 01:00:00 --max-running 3 --setup true > /dev/null 2>&1
check "--cpus 1024 and the other job array options with --slurm --dry-run exit 0" test $? = 0
check "with --slurm --dry-run they are in the batch script" \
  grep -qF -- "--cpus-per-task=1024" "$tmp/cpus/slurm/sweep.sbatch"

# Sweep file errors name the file, the line and the key.
printf 'scenario = "x.toml"\nout = "o"\n[seeds]\ncount = 0\n' > "$tmp/err.toml"
"$medea" sweep "$tmp/err.toml" > /dev/null 2> "$tmp/err.err"
check "a bad sweep file exits 2" test $? = 2
check "a bad sweep file's error names file, line and key" \
  grep -q "err.toml:4: seeds.count: expected an integer from 1 to 1000000, got 0" "$tmp/err.err"

# Plots from the collected tables: valid images of the requested size.
png_size() {  # prints "WIDTH HEIGHT" from the PNG header (IHDR: bytes 16..23, big-endian)
  local b
  b=($(od -An -tu1 -j16 -N8 "$1"))
  echo "$(( (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3] )) $(( (b[4] << 24) | (b[5] << 16) | (b[6] << 8) | b[7] ))"
}
png_ok() {  # png_ok FILE W H
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] && [ "$(png_size "$1")" = "$2 $3" ]
}
svg_ok() {  # svg_ok FILE W H: parses as XML, root svg with those attributes
  xmllint --noout "$1" 2> /dev/null &&
    [ "$(xmllint --xpath 'string(/*[local-name()="svg"]/@width)' "$1")" = "$2" ] &&
    [ "$(xmllint --xpath 'string(/*[local-name()="svg"]/@height)' "$1")" = "$3" ]
}
"$medea" plot "$tmp/whole/table.csv" --kind over-generations --y active_robots --group robots.count \
  --out "$tmp/fig/active" > /dev/null 2>&1
check "plot over-generations exits 0" test $? = 0
"$medea" plot "$tmp/whole/summary.csv" --kind success-vs-population --x robots.count --group seed \
  --out "$tmp/fig/success" --width 640 --height 480 > /dev/null 2>&1
check "plot success-vs-population exits 0" test $? = 0
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x robots.count \
  --out "$tmp/fig/box" --width 1000 --height 600 > /dev/null 2>&1
check "plot box exits 0" test $? = 0
check "over-generations PNG is 800 x 500" png_ok "$tmp/fig/active.png" 800 500
check "over-generations SVG is 800 x 500" svg_ok "$tmp/fig/active.svg" 800 500
check "success PNG is 640 x 480" png_ok "$tmp/fig/success.png" 640 480
check "success SVG is 640 x 480" svg_ok "$tmp/fig/success.svg" 640 480
check "box PNG is 1000 x 600" png_ok "$tmp/fig/box.png" 1000 600
check "box SVG is 1000 x 600" svg_ok "$tmp/fig/box.svg" 1000 600
check "the gnuplot script is kept beside the figure" grep -q "set terminal pngcairo" "$tmp/fig/box.gp"
check "the figure has axis labels, a sweep axis with its unit" \
  grep -qF "set xlabel 'robots.count [robots]'" "$tmp/fig/box.gp"
# The heat map of final positions, from the final_positions.csv that collect wrote per run.
check "collect writes each run's final positions" \
  test "$(find "$tmp/whole/runs" -name final_positions.csv | wc -l)" = 8
"$medea" plot "$tmp/whole/points.csv" --kind final-positions --y distance \
  --out "$tmp/fig/final" > /dev/null 2>&1
check "plot final-positions exits 0" test $? = 0
check "final-positions PNG is 800 x 500" png_ok "$tmp/fig/final.png" 800 500
check "final-positions SVG is 800 x 500" svg_ok "$tmp/fig/final.svg" 800 500
check "final-positions has 20 bins per population" test "$(grep -vc '^#' "$tmp/fig/final.dat")" = 40
check "each population's shares sum to 1" awk '!/^#/ { s[$1] += $3 } END { for (x in s) if (s[x] < 0.999 || s[x] > 1.001) exit 1 }' "$tmp/fig/final.dat"
"$medea" plot "$tmp/whole/summary.csv" --kind final-positions --out "$tmp/fig/bad" > /dev/null 2> "$tmp/bad.err"
check "final-positions on another table exits 2" test $? = 2
check "final-positions on another table asks for points.csv" grep -q "expected a sweep's points.csv" "$tmp/bad.err"
"$medea" plot "$tmp/whole/points.csv" --kind final-positions --y speed --out "$tmp/fig/bad" > /dev/null 2> "$tmp/bad.err"
check "final-positions with another --y exits 2" test $? = 2

# PDF besides PNG and SVG, or the one format --out names; the paper style's sizes.
pdf_box() {  # prints the first page's MediaBox: "0 0 W H" in points
  grep -a -o 'MediaBox \[[^]]*\]' "$1" | head -1 | tr -d '[]' | awk '{print $2, $3, $4, $5}'
}
check "every figure is also a PDF" test "$(head -c 5 "$tmp/fig/box.pdf")" = "%PDF-"
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x robots.count --style paper \
  --out "$tmp/fig/paper.pdf" > /dev/null 2>&1
check "--out FILE.pdf writes the PDF alone" test -s "$tmp/fig/paper.pdf" -a ! -e "$tmp/fig/paper.png"
check "a paper PDF is one column, 3.5 x 2.5 in" test "$(pdf_box "$tmp/fig/paper.pdf")" = "0 0 252 180"
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x robots.count --style paper \
  --out "$tmp/fig/paper.png" > /dev/null 2>&1
check "a paper PNG is 3.5 x 2.5 in at 300 dpi" png_ok "$tmp/fig/paper.png" 1050 750
check "a paper figure has no title (its caption is the paper's)" grep -q "^  # set title" "$tmp/fig/paper.gp"

# n on the figure and in its data file, equal to the table's.
summary_runs=$(( $(wc -l < "$tmp/whole/summary.csv") - 1 ))
check "success: the data's runs add up to the summary's" \
  test "$(awk '!/^#/ && NF { n += $4 } END { print n }' "$tmp/fig/success.dat")" = "$summary_runs"
check "success: each rate lies in its Wilson interval, inside [0, 1]" \
  awk '!/^#/ && NF { if (!(0 <= $5 && $5 <= $2 && $2 <= $6 && $6 <= 1)) exit 1 }' "$tmp/fig/success.dat"
check "success: the legend gives n" grep -q "n = 1 run each" "$tmp/fig/success.gp"
check "box: the data's n adds up to the summary's" \
  test "$(awk '/^$/ { exit } !/^#/ { n += $8 } END { print n }' "$tmp/fig/box.dat")" = "$summary_runs"
check "box: n above each box, and the runs as points" \
  grep -q "sprintf('n=%d', \$8)) with labels.*title 'runs'" <(tr -d '\\\n' < "$tmp/fig/box.gp")
check "over-generations: every run at generation 0" \
  test "$(awk '!/^#/ && $1 == 0 { n += $5 } END { print n }' "$tmp/fig/active.dat")" = "$summary_runs"
check "labels come from the data dictionary, with units" grep -q "set ylabel 'mean sigma'" "$tmp/fig/box.gp"
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_list_size --x robots.count \
  --out "$tmp/fig/list.svg" > /dev/null 2>&1
check "an indicator's label has its unit" grep -qF "set ylabel 'mean list size [genomes]'" "$tmp/fig/list.gp"
# The failing sweep's completed point is enough for an axis in px.
"$medea" plot "$tmp/bad/summary.csv" --kind box --y mean_sigma --x medea.radio_radius \
  --out "$tmp/fig/radius.svg" > /dev/null 2>&1
check "a sweep axis's label has the unit of its scenario key" \
  grep -qF "set xlabel 'medea.radio_radius [px]'" "$tmp/fig/radius.gp"

# Choosing rows: --where, --facet, and no pooling over an axis the figure does not show.
"$medea" plot "$tmp/whole/table.csv" --kind over-generations --y active_robots \
  --where robots.count=80 --group robots.count --out "$tmp/fig/where80" > /dev/null 2>&1
check "--where keeps that setting's runs" \
  test "$(awk '!/^#/ && $1 == 0 { n += $5 } END { print n }' "$tmp/fig/where80.dat")" = 4
check "--where is said on the figure" grep -q "where robots.count=80" "$tmp/fig/where80.gp"
colour_of() { grep -o "lc rgb '#[0-9a-f]*' title 'robots.count = 80" "$1" | cut -d"'" -f2; }
check "a value has the same colour in every figure" test "$(colour_of "$tmp/fig/where80.gp")" = "$(colour_of "$tmp/fig/active.gp")"
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x seed --out "$tmp/fig/pooled" > /dev/null 2> "$tmp/pooled.err"
check "an axis that varies and is not shown is refused (exit 2)" test $? = 2
check "the refusal names the axis and how to choose it" \
  grep -q "the runs differ in robots.count (60, 80), which this figure does not show: choose one with --where robots.count=60" "$tmp/pooled.err"
check "the refusal is one line" test "$(wc -l < "$tmp/pooled.err")" = 1
check "and leaves no figure" test ! -e "$tmp/fig/pooled.png" -a ! -e "$tmp/fig/pooled.gp"
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x seed --pool robots.count \
  --out "$tmp/fig/pooled" > /dev/null 2>&1
check "--pool pools on purpose and says so" grep -q "pooled over robots.count" "$tmp/fig/pooled.gp"
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x seed --facet robots.count \
  --out "$tmp/fig/facet" > /dev/null 2>&1
check "--facet draws one panel per value" test "$(grep -c '^  data = ' "$tmp/fig/facet.gp")" = 2
check "each panel's data has its runs" \
  test "$(awk '/^$/ { exit } !/^#/ { n += $8 } END { print n }' "$tmp/fig/facet.2.dat")" = 4
check "a faceted PNG has the requested size" png_ok "$tmp/fig/facet.png" 800 500
"$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x robots.count --where robots.count=70 \
  --out "$tmp/fig/none" > /dev/null 2> "$tmp/none.err"
check "--where that keeps nothing lists the values" grep -q "no row has it; robots.count takes 60, 80" "$tmp/none.err"
PATH=/nonexistent "$medea" plot "$tmp/whole/summary.csv" --kind box --y mean_sigma --x robots.count \
  --out "$tmp/fig/nognuplot" > /dev/null 2> "$tmp/nognuplot.err"
check "plot without gnuplot exits 1" test $? = 1
check "plot without gnuplot says so" grep -q "gnuplot not found on PATH" "$tmp/nognuplot.err"

report "sweep tests"
