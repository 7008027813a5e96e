#!/usr/bin/env bash
# End-to-end checks of `medea view` and `medea frame` as a user runs them: outputs, exit codes,
# one-line errors, and no file left behind by a failure.
#   tests/cli/view_cli_tests.sh PATH/TO/medea
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh

golden=golden/two_suns_async_20x10.mlog
cp "$golden" "$tmp/run.mlog"

run view "$tmp/run.mlog"
check "view exits 0" code_is 0
check "view writes view.html beside the log" test -s "$tmp/view.html"
check "view says which frame spacing it used" stdout_has "one every 1 step"
check "the page holds its data" grep -q 'id="medea-meta"' "$tmp/view.html"
check "the page needs no network" bash -c "! grep -qE '(src|href)=\"https?://' '$tmp/view.html'"

run view "$tmp/run.mlog" --every 10 --from 2 --to 4 --out "$tmp/window.html"
check "a window of generations exits 0" code_is 0
check "a window of generations has 121 frames" stdout_has "121 frames, one every 10 steps"

# A corrupt log: one byte flipped inside the first events frame.
cp "$golden" "$tmp/corrupt.mlog"
printf '\xff\xff\xff\xff' | dd of="$tmp/corrupt.mlog" bs=1 seek=3000 conv=notrunc 2> /dev/null
run view "$tmp/corrupt.mlog" --out "$tmp/corrupt.html"
check "a corrupt log exits 2" code_is 2
check "a corrupt log gets the reader's message" stderr_has "corrupt"
check "a corrupt log gets one line" test "$(wc -l < "$tmp/stderr")" = 1
check "a corrupt log writes no page" test ! -e "$tmp/corrupt.html"
check "a corrupt log leaves no partial page" test ! -e "$tmp/corrupt.html.partial"

run view "$tmp/missing.mlog"
check "a missing log exits 2" code_is 2
run view "$tmp/run.mlog" --to 11
check "--to past the run's end exits 2" code_is 2
check "--to past the run's end says so" stderr_has "--to 11 is past the run's last generation"
run view "$tmp/run.mlog" --to 10
check "--to one past the last generation (9) exits 2" code_is 2
run view "$tmp/run.mlog" --from 10
check "--from past the last generation exits 2" code_is 2
check "--from past the last generation says so" stderr_has "--from 10 is past the run's last generation, 9"
run view "$tmp/run.mlog" --every 10 --from 9 --to 9 --out "$tmp/last.html"
check "--from G --to G shows generation G alone" stdout_has "41 frames, one every 10 steps"
run view "$tmp/run.mlog" --every 0
check "--every 0 exits 2" code_is 2

run frame "$tmp/run.mlog" --at 1700 --out "$tmp/still.svg" --colour lineage
check "frame exits 0" code_is 0
check "frame's SVG parses" xmllint --noout "$tmp/still.svg"
check "frame has one robot element per robot" \
  test "$(xmllint --xpath 'count(//*[local-name()="g"][@class="robot"])' "$tmp/still.svg")" = 20
# Cluster colours are the clusters of medea genomes --pca at the step's generation: a
# synchronous run, so that every active robot carries its generation's genome mid-generation.
sync=golden/two_suns_20x10.mlog
run frame "$sync" --at 2200 --out "$tmp/clusters.svg" --colour cluster
check "frame --colour cluster exits 0" code_is 0
check "frame --colour cluster's legend names generation 5's clusters" \
  grep -q "genome clusters of generation 5: " "$tmp/clusters.svg"
"$medea" genomes "$sync" --pca --clusters-at 5 --out "$tmp/g" > /dev/null 2>&1
# robot -> fill colour in the still, robot -> the colour of its cluster in the analysis.
sed -n 's/.*data-robot="\([0-9]*\)"><circle [^>]* fill="\(#[0-9a-f]*\)".*/\1 \2/p' \
  "$tmp/clusters.svg" | LC_ALL=C sort > "$tmp/still_fills"
awk -F, 'BEGIN { split("#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b", hue, " ") }
  NR > 1 { print $3, hue[$2] }' "$tmp/g_clusters.csv" | LC_ALL=C sort > "$tmp/pca_fills"
check "every robot of a genome cluster is drawn in its cluster's colour" \
  test -s "$tmp/pca_fills" -a -z "$(LC_ALL=C join "$tmp/pca_fills" "$tmp/still_fills" | awk '$2 != $3')"
check "the other robots are drawn as not clustered" \
  test -z "$(LC_ALL=C join -v 2 "$tmp/pca_fills" "$tmp/still_fills" | awk '$2 != "#b9bec7"')"
run frame "$sync" --at 2200 --out "$tmp/region.svg" --colour region
check "frame --colour region exits 0" code_is 0
check "frame --colour region's legend names the regions" grep -q "toward the sun (within 0.25)" "$tmp/region.svg"
printf 'name = "no sun"\n[controller]\ninputs = ["proximity"]\n[run]\ngenerations = 1\n[medea]\nlifetime = 20\n' > "$tmp/nosun.toml"
"$medea" run "$tmp/nosun.toml" --out "$tmp/nosun" --quiet > /dev/null 2>&1
run frame "$tmp/nosun/run.mlog" --at 10 --out "$tmp/nosun.svg" --colour region
check "frame --colour region without a sun exits 2 with one line" \
  test "$(cat "$tmp/code")" = 2 -a "$(wc -l < "$tmp/stderr")" = 1
check "frame --colour region without a sun writes nothing" test ! -e "$tmp/nosun.svg"
run frame "$tmp/run.mlog" --at 100 --out "$tmp/bad.svg" --colour rainbow
check "an unknown --colour exits 2" code_is 2
check "an unknown --colour gets one line naming the choices" stderr_has "expected state, lineage, sigma, energy, region or cluster"
check "an unknown --colour writes nothing" test ! -e "$tmp/bad.svg"
run frame "$tmp/run.mlog" --at 4001 --out "$tmp/late.svg"
check "--at beyond the run's end exits 2" code_is 2
check "--at beyond the run's end gets one line" test "$(wc -l < "$tmp/stderr")" = 1
check "--at beyond the run's end writes nothing" test ! -e "$tmp/late.svg"
run frame "$tmp/corrupt.mlog" --at 100 --out "$tmp/corrupt.svg"
check "frame of a corrupt log exits 2" code_is 2

# A branch's log starts at its branch point, with genomes born in its parent: the page refuses
# it, and frame draws its own steps in the colours the simulation's state gives.
run run scenarios/two_suns.toml --generations 3 --set robots.count=20 --set run.snapshot_every=1 \
  --out "$tmp/parent" -q
run run --from "$tmp/parent/run.mlog" --at 1 --out "$tmp/branch" -q
check "the branch for the view checks runs" code_is 0
run view "$tmp/branch/run.mlog" --out "$tmp/branch.html"
check "view of a branch exits 2" code_is 2
check "view of a branch says why, in one line" \
  bash -c "grep -q 'is a branch of another log' '$tmp/stderr' && test \$(wc -l < '$tmp/stderr') = 1"
check "view of a branch writes no page" test ! -e "$tmp/branch.html"
run frame "$tmp/branch/run.mlog" --at 500 --out "$tmp/branch500.svg"
check "frame of a branch's step exits 0" code_is 0
run frame "$tmp/parent/run.mlog" --at 500 --out "$tmp/parent500.svg"
check "frame of a branch without --set draws what the parent draws" \
  cmp -s "$tmp/branch500.svg" "$tmp/parent500.svg"
run frame "$tmp/branch/run.mlog" --at 100 --out "$tmp/branch100.svg"
check "frame of a step before the branch point exits 2" code_is 2
check "frame of a step before the branch point says so" stderr_has "from generation 1, step 400): --at 100 comes before it"
check "frame of a step before the branch point writes nothing" test ! -e "$tmp/branch100.svg"
run frame "$tmp/branch/run.mlog" --at 500 --out "$tmp/lineage.svg" --colour lineage
check "frame --colour lineage of a branch exits 2" code_is 2
check "frame --colour lineage of a branch says which colours it can draw" stderr_has "use state, energy or region"
run frame "$tmp/branch/run.mlog" --at 1201 --out "$tmp/late.svg"
check "frame of a branch names its steps" stderr_has "outside the run (steps 400 to 1200)"

# A run that stopped at extinction (step 1200 of the 2400 planned): its later steps never ran.
"$medea" run scenarios/two_suns.toml --set robots.count=10 --set medea.radio_radius=16 \
  --set run.stop_at_extinction=true --set run.snapshot_every=1 --generations 6 -q \
  --out "$tmp/extinct" > /dev/null
check "the extinct run stops at step 1200" grep -q "extinct,1200000" "$tmp/extinct/outcome.csv"
run view "$tmp/extinct/run.mlog" --out "$tmp/extinct.html"
check "view of a run stopped at extinction exits 0" code_is 0
check "view of a run stopped at extinction ends at its last step" stdout_has "1201 frames"
run view "$tmp/extinct/run.mlog" --from 4 --out "$tmp/extinct4.html"
check "view --from after the extinction exits 2" code_is 2
check "view --from after the extinction says when it stopped" \
  stderr_has "--from 4: the run stopped at extinction at step 1200"
run frame "$tmp/extinct/run.mlog" --at 2400 --out "$tmp/never.svg"
check "frame of a step after the extinction exits 2" code_is 2
check "frame of a step after the extinction says why" \
  stderr_has "--at 2400 is after the run's end: it stopped at extinction at step 1200"
check "frame of a step after the extinction writes no SVG" test ! -e "$tmp/never.svg"
run frame "$tmp/extinct/run.mlog" --at 1200 --out "$tmp/last.svg"
check "frame of the extinction's step exits 0" code_is 0
run verify "$tmp/extinct/run.mlog" --from 3
check "verify --from past the generation the run stopped in exits 2" code_is 2
check "verify --from past it names the last" stderr_has "--from 3 is past the run's last generation, 2"
run verify "$tmp/extinct/run.mlog" --from 2
check "verify --from the generation it stopped in exits 0" code_is 0
run consensus "$tmp/extinct/run.mlog"
check "consensus of a run stopped at extinction exits 0" code_is 0
check "consensus classifies it in the generation it stopped in" \
  stdout_has "extinction (generation 2, 0 active"

# A page or still that cannot be written exits 1, as their help says.
run view "$tmp/run.mlog" --every 10 --out "$tmp/nodir/x.html"
check "view into a missing folder exits 1" code_is 1
run view --help
check "view --help says a page that cannot be written exits 1" \
  stdout_has "1 if the re-run diverges from the log or the page cannot be written;"
run frame "$tmp/run.mlog" --at 100 --out "$tmp/nodir/x.svg"
check "frame into a missing folder exits 1" code_is 1
run frame --help
check "frame --help says an SVG that cannot be written exits 1" \
  stdout_has "1 if the re-run diverges from the log or the SVG cannot be written;"

report view_cli_tests
