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
  "$medea" run "${args[@]}" -q --seed 5 --out "$tmp/$name-whole" > /dev/null
  whole_ms=$((($(date +%s%N) - start) / 1000000 + 1))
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
        "$medea" run --resume "$dir" -q > /dev/null 2> "$dir.resume.err"
        rcode=$?
        if [ "$rcode" -eq 0 ]; then
          resumed=$((resumed + 1))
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
check "most kills came after a snapshot and were resumed" test "$resumed" -ge $((total / 2))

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

report "resume tests"
