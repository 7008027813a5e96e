#!/usr/bin/env bash
# Stop and resume, as a user does it: `medea run` killed at random moments, with SIGKILL (no
# warning) and with SIGTERM (the run writes a snapshot at its next checkpoint, then stops), then
# `medea run --resume DIR`, must leave the files of an uninterrupted run, byte for byte (cmp);
# and --resume refuses, with exit 2 and one line, what it cannot resume.
#   tests/cli/resume_tests.sh PATH/TO/medea [KILLS PER SIGNAL AND SCENARIO]
set -uo pipefail
medea=$(realpath "$1")
kills=${2:-20}
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh
RANDOM=7  # the same kill moments on every run of the test

files="run.mlog indicators.csv outcome.csv scenario.toml"
same_files() {  # same_files DIR_A DIR_B
  local f
  for f in $files; do cmp -s "$1/$f" "$2/$f" || return 1; done
}

declare -A scenario_args=(
  [synchronous]="scenarios/two_suns.toml --generations 16 --set run.snapshot_every=1"
  [asynchronous]="scenarios/two_suns.toml --generations 16 --set run.snapshot_every=2 --set clock.mode=asynchronous --set clock.period_drift=0.01 --pose-every 50"
  [commons]="scenarios/commons.toml --generations 16 --set run.snapshot_every=1 --set robots.count=150"
  [two_suns_real]="scenarios/two_suns_real.toml --generations 12 --set run.snapshot_every=1 --set reality_gap.dropout_per_minute=3"
)

resumed=0
names=(synchronous asynchronous commons two_suns_real)
for name in "${names[@]}"; do
  read -r -a args <<< "${scenario_args[$name]}"
  start=$(date +%s%N)
  "$medea" run "${args[@]}" -q --seed 5 --out "$tmp/$name-whole" > "$tmp/$name-whole.out"
  whole_ms=$((($(date +%s%N) - start) / 1000000 + 1))
  whole_robot_steps=$(sed -n 's/^done: .*: \([0-9]*\) robot-steps in .*/\1/p' "$tmp/$name-whole.out")
  bad=0
  for signal in KILL TERM; do
    for i in $(seq "$kills"); do
      dir="$tmp/$name-$signal-$i"
      "$medea" run "${args[@]}" -q --seed 5 --out "$dir" > /dev/null 2> "$dir.err" &
      pid=$!
      # A moment anywhere in the run, or a little after its end.
      ms=$((RANDOM % (whole_ms + whole_ms / 5 + 1)))
      sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
      kill -s "$signal" "$pid" 2> /dev/null
      { wait "$pid"; } 2> /dev/null  # no "Killed" line from the shell
      code=$?
      if [ "$code" -ne 0 ]; then
        if [ -e "$dir/outcome.csv" ]; then
          # Killed as it exited, after outcome.csv (written last) was there: the run is complete.
          same_files "$tmp/$name-whole" "$dir" || { bad=$((bad + 1)); echo "  $name $signal $i: complete after a kill, but the files differ" >&2; }
          continue
        fi
        if [ "$signal" = TERM ] && [ -e "$dir/run.mlog" ] && ! grep -q "resume with: medea run --resume $dir" "$dir.err"; then
          # Killed before the run could install its handler (while starting up), or mid-way
          # without a word: only the first is allowed, and leaves no log.
          bad=$((bad + 1)); echo "  $name $signal $i: exit $code without the resume line" >&2
        fi
        "$medea" run --resume "$dir" -q > "$dir.resume.out" 2> "$dir.resume.err"
        rcode=$?
        if [ "$rcode" -eq 0 ]; then
          resumed=$((resumed + 1))
          # The summary counts the robot-steps simulated since the snapshot, no more.
          read -r robots steps from < <(sed -n 's/^done: .* of \([0-9]*\) robots, .*: \([0-9]*\) robot-steps from step \([0-9]*\) in .*/\1 \2 \3/p' "$dir.resume.out")
          if [ -z "$from" ] || [ $((steps + from * robots)) -ne "$whole_robot_steps" ]; then
            bad=$((bad + 1)); echo "  $name $signal $i: resumed summary: $(head -1 "$dir.resume.out") (the whole run: $whole_robot_steps robot-steps)" >&2
          fi
        elif [ "$rcode" -eq 2 ] && grep -qE "has no snapshot to resume from|does not exist" "$dir.resume.err"; then
          continue  # killed before the first snapshot: there is nothing to resume
        else
          bad=$((bad + 1)); echo "  $name $signal $i: resume exit $rcode: $(cat "$dir.resume.err")" >&2
          continue
        fi
      fi
      same_files "$tmp/$name-whole" "$dir" || { bad=$((bad + 1)); echo "  $name $signal $i: files differ (killed after $ms ms, exit $code)" >&2; }
    done
  done
  check "$name: runs killed at $((2 * kills)) moments and resumed equal the uninterrupted run" test "$bad" -eq 0
done
total=$((2 * ${#names[@]} * kills))
echo "resume tests: $resumed of $total kills resumed from a snapshot"
# Kills before a run's first snapshot have nothing to resume; under load the runs are slower
# and more kills land there, so a third resumed is the bar (about half is usual).
check "a third of the kills or more came after a snapshot and were resumed" test "$resumed" -ge $((total / 3))

# What --resume refuses.
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --out "$tmp/complete" -q
cp -r "$tmp/complete" "$tmp/complete-copy"
run run --resume "$tmp/complete"
check "resuming a complete run exits 2" code_is 2
check "resuming a complete run says so" stderr_has "is complete: nothing to resume"
check "resuming a complete run leaves it as it was" same_files "$tmp/complete" "$tmp/complete-copy"

run run --resume "$tmp/nothing-here"
check "resuming a directory without a log exits 2" code_is 2
check "resuming a directory without a log says so" stderr_has "nothing to resume"

cp -r "$tmp/complete" "$tmp/edited"
rm "$tmp/edited/outcome.csv"
head -c -100 "$tmp/complete/run.mlog" > "$tmp/edited/run.mlog"  # cut the trailer
sed -i 's/count = 20/count = 21/' "$tmp/edited/scenario.toml"
run run --resume "$tmp/edited"
check "resuming with an edited scenario.toml exits 2" code_is 2
check "resuming with an edited scenario.toml says why" stderr_has "is not the scenario its log was run from"
rm "$tmp/edited/scenario.toml"
run run --resume "$tmp/edited"
check "resuming without scenario.toml exits 2" code_is 2
check "resuming without scenario.toml says it is missing" stderr_has "edited/scenario.toml is missing"

"$medea" run scenarios/two_suns.toml --generations 40 --set run.snapshot_every=0 -q --out "$tmp/none" > /dev/null &
pid=$!
sleep 0.3
kill -s KILL "$pid"
{ wait "$pid"; } 2> /dev/null
run run --resume "$tmp/none"
check "resuming a run killed before any snapshot exits 2" code_is 2
check "resuming a run killed before any snapshot says so" stderr_has "has no snapshot to resume from"

run run --resume "$tmp/complete" --seed 3
check "--resume with --seed exits 2" code_is 2
check "--resume with --seed says they do not combine" stderr_has "cannot be combined with --seed"
run run scenarios/two_suns.toml --resume "$tmp/complete"
check "--resume with a scenario file exits 2" code_is 2

# What-if branches: run --from LOG --at G [--set ...], then verify and diff the branch.
run run scenarios/two_suns.toml --generations 16 --set run.snapshot_every=4 --set robots.count=40 --seed 5 -q --out "$tmp/parent"
check "the parent run exits 0" code_is 0
run run --from "$tmp/parent/run.mlog" --at 9 --out "$tmp/same" -q
check "a branch without --set exits 0" code_is 0
check "a branch counts the robot-steps it simulated, from its branch point" \
  stdout_has "128000 robot-steps from step 3200 in"
check "a branch without --set has the parent's indicators" cmp -s "$tmp/parent/indicators.csv" "$tmp/same/indicators.csv"
check "a branch without --set has the parent's outcome" cmp -s "$tmp/parent/outcome.csv" "$tmp/same/outcome.csv"
run diff "$tmp/parent/run.mlog" "$tmp/same/run.mlog"
check "diff of a parent and its unchanged branch exits 0" code_is 0
check "diff names the branch point" stdout_has "B is a branch of A from generation 8 (step 3200), from the parent's very state there"
check "diff: identical after the branch point" stdout_has "after the branch point the events are identical"
frames_ab=$(grep -o "in the branch's [0-9]* frames" "$tmp/stdout")
run diff "$tmp/same/run.mlog" "$tmp/parent/run.mlog"
check "diff counts the branch's frames whichever log comes first" \
  stdout_has "${frames_ab:-no frame count}"
run run --from "$tmp/parent/run.mlog" --at 8 --set medea.radio_radius=64 --out "$tmp/wide" -q
check "a branch with --set exits 0" code_is 0
run dump --header "$tmp/wide/run.mlog" --kinds checkpoint
check "the branch's header names its parent and branch point" stdout_has "# branch_of: 0x"
run verify "$tmp/wide/run.mlog"
check "a branch verifies on its own" code_is 0
run verify "$tmp/wide/run.mlog" --jobs 2
check "a branch verifies in parallel" code_is 0
run diff "$tmp/parent/run.mlog" "$tmp/wide/run.mlog"
check "diff of a changed branch exits 1" code_is 1
check "diff of a changed branch names the branch point" stdout_has "B is a branch of A from generation 8"
check "diff of a changed branch shows the changed key" stdout_has "radio_radius = 64"
check "diff of a changed branch does not say the streams part before their first checkpoint" \
  stdout_has "last checkpoint that agreed: none among the events compared (from #0 on"
run genealogy "$tmp/wide/run.mlog"
check "genealogy of a branch says its genealogy starts in the parent" stderr_has "is a branch of another log"
run consensus "$tmp/wide/run.mlog"
check "a branch re-runs from its first snapshot (consensus)" code_is 0
# A window must name the branch's own generations (8 to 15) and the run's.
run verify "$tmp/wide/run.mlog" --from 8 --to 9
check "a branch verifies a window of its own generations" code_is 0
check "the window starts at the branch point, and ends at the next snapshot" \
  stdout_has "identical from step 3200 to step 4800"
run verify "$tmp/wide/run.mlog" --to 7
check "verify --to before the branch point exits 2" code_is 2
check "verify --to before the branch point says where the branch starts" \
  stderr_has "--to 7 is before generation 8, where this branch starts"
run verify "$tmp/wide/run.mlog" --from 3
check "verify --from before the branch point exits 2" code_is 2
run verify "$tmp/parent/run.mlog" --to 16
check "verify --to past the run's last generation exits 2" code_is 2
check "verify --to past the run says which is the last" \
  stderr_has "--to 16 is past the run's last generation, 15"
run verify "$tmp/parent/run.mlog" --from 16
check "verify --from past the run's last generation exits 2" code_is 2
run verify "$tmp/parent/run.mlog" --from 9
check "verify --from alone exits 0" code_is 0
check "verify --from alone says it checked to the end" stdout_has "identical from step 3200 to the end: "
check "verify --from alone says which steps it left out" \
  stdout_has "(the steps before step 3200 were not checked)"
run consensus "$tmp/wide/run.mlog" --generations 7
check "consensus of a generation before the branch point exits 2" code_is 2
check "consensus before the branch point names the first it can classify" \
  stderr_has "--generations: 7 is before generation 8, the first this branch's log can classify"
run consensus "$tmp/wide/run.mlog" --generations 8,15
check "consensus of the branch's own generations exits 0" code_is 0
check "consensus classifies both" stdout_has " at 8, "
run genomes "$tmp/wide/run.mlog" --pca --clusters-at 2 --out "$tmp/wide/space"
check "genomes --clusters-at before the branch point exits 2" code_is 2
check "genomes --clusters-at before the branch point says so" \
  stderr_has "--clusters-at 2: before generation 8, where this branch starts"
run run --from "$tmp/parent/run.mlog" --at 8 --set robots.count=41 --out "$tmp/resized" -q
check "a branch that resizes the state exits 2" code_is 2
check "a branch that resizes the state says why" stderr_has "cannot change what sizes the state"
check "a refused branch leaves no outcome.csv" test ! -e "$tmp/resized/outcome.csv"
run run --from "$tmp/parent/run.mlog" --at 17 --out "$tmp/late" -q
check "--at past the parent's end exits 2" code_is 2
check "--at past the parent's end says how long it ran" \
  stderr_has "--at 17 is past the end of the parent's run: it has 16 generations (0 to 15)"
check "--at past the parent's end writes nothing" test ! -e "$tmp/late"
run run --from "$tmp/parent/run.mlog" --at 16 --set run.generations=18 --out "$tmp/longer" -q
check "--at the parent's end goes on longer" code_is 0
head -c 200000 "$tmp/parent/run.mlog" > "$tmp/parent_cut.mlog"
run run --from "$tmp/parent_cut.mlog" --at 15 --out "$tmp/from_cut" -q
check "a branch of a truncated parent exits 0" code_is 0
check "a branch of a truncated parent says the parent is cut" \
  stderr_has "parent_cut.mlog is truncated at offset"
python3 -c "import sys; b=bytearray(open(sys.argv[1],'rb').read()); b[len(b)//3]^=0xff; open(sys.argv[2],'wb').write(b)" \
  "$tmp/parent/run.mlog" "$tmp/parent_bad.mlog"
run run --from "$tmp/parent_bad.mlog" --at 15 --out "$tmp/from_bad" -q
check "a branch of a corrupt parent says where it is corrupt" stderr_has "parent_bad.mlog is corrupt at offset"
run run --from "$tmp/parent/run.mlog" --out "$tmp/no-at" -q
check "--from without --at exits 2" code_is 2
run run --from "$tmp/parent/run.mlog" --at 8 --seed 2 --out "$tmp/seeded" -q
check "--from with --seed exits 2" code_is 2
run run --at 8 scenarios/two_suns.toml -q
check "--at without --from exits 2" code_is 2

report "resume tests"
