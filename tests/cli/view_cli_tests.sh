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

run view "$tmp/run.mlog" --every 10 --from 2 --to 5 --out "$tmp/window.html"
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
check "--to past the run's end says so" stderr_has "--to 11 is past the run's end"
run view "$tmp/run.mlog" --every 0
check "--every 0 exits 2" code_is 2

run frame "$tmp/run.mlog" --at 1700 --out "$tmp/still.svg" --colour lineage
check "frame exits 0" code_is 0
check "frame's SVG parses" xmllint --noout "$tmp/still.svg"
check "frame has one robot element per robot" \
  test "$(xmllint --xpath 'count(//*[local-name()="g"][@class="robot"])' "$tmp/still.svg")" = 20
run frame "$tmp/run.mlog" --at 100 --out "$tmp/bad.svg" --colour rainbow
check "an unknown --colour exits 2" code_is 2
check "an unknown --colour gets one line naming the choices" stderr_has "expected state, lineage, sigma or energy"
check "an unknown --colour writes nothing" test ! -e "$tmp/bad.svg"
run frame "$tmp/run.mlog" --at 4001 --out "$tmp/late.svg"
check "--at beyond the run's end exits 2" code_is 2
check "--at beyond the run's end gets one line" test "$(wc -l < "$tmp/stderr")" = 1
check "--at beyond the run's end writes nothing" test ! -e "$tmp/late.svg"
run frame "$tmp/corrupt.mlog" --at 100 --out "$tmp/corrupt.svg"
check "frame of a corrupt log exits 2" code_is 2

report view_cli_tests
