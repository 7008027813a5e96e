#!/usr/bin/env bash
# Runs docs/tutorial.md as a user would: every ```sh block with bash, every ```python block
# with Debian's python3 and every ```r block with Debian's Rscript, in order, in a scratch copy
# of the repository's scenarios and sweeps with PATH/TO/medea first on the PATH. The R blocks'
# row counts are checked against sqlite3 and pandas.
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

# Splits the tutorial into block-NNN.sh, block-NNN.py and block-NNN.r, in order.
awk -v dir="$tmp" '
  /^```(sh|python|r)$/ { n++; ext = ($0 ~ /python/) ? "py" : ($0 ~ /r$/) ? "r" : "sh";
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
    *.r) echo "echo '== $name' >&2; /usr/bin/Rscript $block | tee $block.out" >> "$script" ;;
  esac
done
(cd "$tmp/work" && bash "$script") > "$tmp/out" 2> "$tmp/err"
code=$?
check "every block of docs/tutorial.md runs (last block: $(grep '^== ' "$tmp/err" | tail -1))" test "$code" = 0
[ "$code" = 0 ] || tail -20 "$tmp/err" >&2
check "the tutorial has an R block" test -n "$(ls "$tmp"/block-*.r 2>/dev/null)"
# R read the same rows as sqlite3 (the database) and pandas (the CSV).
r_counts=$(cat "$tmp"/block-*.r.out 2>/dev/null | grep '^births:')
sql_births=$(sqlite3 "$tmp/work/out/tut/run.sqlite" "SELECT count(*) FROM births" 2>/dev/null)
pd_rows=$(/usr/bin/python3 -c 'import pandas, sys; print(len(pandas.read_csv(sys.argv[1])))' \
  "$tmp/work/out/tut/csv/indicators.csv" 2>/dev/null)
check "R's RSQLite reads every birth sqlite3 counts ($sql_births)" \
  test -n "$sql_births" -a "$(awk '{ print $2 }' <<< "$r_counts")" = "$sql_births"
check "R's read.csv reads every row pandas reads ($pd_rows)" \
  test -n "$pd_rows" -a "$(awk '{ print $4 }' <<< "$r_counts")" = "$pd_rows"
check "the tutorial's run wrote its page" test -s "$tmp/work/out/tut/run/view.html"
check "the tutorial's plot wrote its figure" test -s "$tmp/work/out/tiny/active.png"
check "the tutorial's paper figure is a PDF" test "$(head -c 5 "$tmp/work/out/tiny/success.pdf")" = "%PDF-"

report "tutorial"
