#!/usr/bin/env bash
# Runs docs/tutorial.md as a user would: every ```sh block with bash and every ```python block
# with Debian's python3, in order, in a scratch copy of the repository's scenarios and sweeps
# with PATH/TO/medea first on the PATH. Other blocks (```r) are not run.
#   tests/cli/tutorial_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh

mkdir -p "$tmp/work/build/cli"
ln -s "$medea" "$tmp/work/build/cli/medea"
cp -r scenarios sweeps "$tmp/work/"

# Splits the tutorial into block-NNN.sh and block-NNN.py, in order.
awk -v dir="$tmp" '
  /^```(sh|python)$/ { n++; ext = ($0 ~ /python/) ? "py" : "sh";
                       file = sprintf("%s/block-%03d.%s", dir, n, ext); inside = 1; next }
  /^```/ && inside    { inside = 0; close(file); next }
  inside              { print > file }
' "$root/docs/tutorial.md"
check "the tutorial has shell and Python blocks" \
  test "$(ls "$tmp"/block-*.sh 2>/dev/null | wc -l)" -ge 4 -a "$(ls "$tmp"/block-*.py 2>/dev/null | wc -l)" -ge 2

# The shell blocks share one shell (its PATH), so they run as one script with a marker per block.
script="$tmp/tutorial.sh"
echo 'set -e' > "$script"
for block in "$tmp"/block-*; do
  name=$(basename "$block")
  case "$block" in
    *.sh) { echo "echo '== $name' >&2"; cat "$block"; } >> "$script" ;;
    *.py) echo "echo '== $name' >&2; /usr/bin/python3 $block" >> "$script" ;;
  esac
done
(cd "$tmp/work" && bash "$script") > "$tmp/out" 2> "$tmp/err"
code=$?
check "every block of docs/tutorial.md runs (last block: $(grep '^== ' "$tmp/err" | tail -1))" test "$code" = 0
[ "$code" = 0 ] || tail -20 "$tmp/err" >&2
check "the tutorial's run wrote its page" test -s "$tmp/work/out/tut/run/view.html"
check "the tutorial's plot wrote its figure" test -s "$tmp/work/out/tiny/active.png"
check "the tutorial's paper figure is a PDF" test "$(head -c 5 "$tmp/work/out/tiny/success.pdf")" = "%PDF-"

report "tutorial"
