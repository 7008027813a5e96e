#!/usr/bin/env bash
# End-to-end checks of `medea export` and `medea columns` with the real clients: pandas reads
# the SQLite database and the CSV files (tests/cli/export_check.py: row counts equal dump's per
# kind, the indicators equal the run's indicators.csv, SQLite and CSV agree, the columns table
# documents every column), sqlite3 checks the indexes and the data dictionary, and a failed
# export leaves nothing that looks complete.
#   tests/cli/export_cli_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh
# Debian's python3 (with python3-pandas), whatever python3 comes first on the PATH.
python=/usr/bin/python3

# The kinds `medea dump` counts, one "KIND COUNT" line each.
dump_counts() {
  for kind in birth reception selection inactive restart death revival harvest environment \
    checkpoint pose lifetime evaluation champion; do
    echo "$kind $("$medea" dump --kinds "$kind" "$1" | wc -l)"
  done
}

# Every event kind between them: commons (harvests, deaths, revivals, inactivity), a
# two_suns whose sun moves every 2 generations, with poses, and a (1+1)-RESTART-ONLINE run
# (evaluations, champions, restarts).
"$medea" run scenarios/one_plus_one_restart.toml --generations 30 --seed 3 --set robots.count=3 \
  --set one_plus_one.max_reevaluations=1 --out "$tmp/opo" --quiet > /dev/null
"$medea" run scenarios/commons.toml --generations 8 --seed 2 --set robots.count=40 \
  --out "$tmp/commons" --quiet > /dev/null
"$medea" run scenarios/two_suns.toml --generations 6 --set robots.count=20 \
  --set sun.switch_every_generations=2 --set medea.lifetime=50 --pose-every 25 \
  --out "$tmp/suns" --quiet > /dev/null

for name in commons suns opo; do
  log="$tmp/$name/run.mlog"
  db="$tmp/$name.sqlite"
  run export "$log" --out "$db" --csv "$tmp/$name.csv"
  check "$name: export exits 0" code_is 0
  check "$name: export says what it wrote" stdout_has "wrote $db and $tmp/$name.csv/*.csv"
  check "$name: no temporary file is left" \
    test -z "$(find "$tmp" -name '*.partial*')"
  dump_counts "$log" > "$tmp/$name.counts"
  check "$name: pandas reads both exports: counts, indicators, dictionary" \
    "$python" tests/cli/export_check.py "$db" "$tmp/$name.csv" "$tmp/$name.counts" \
    "$tmp/$name/indicators.csv"
done
check "the commons log has harvests, deaths and revivals" \
  awk '$1 ~ /harvest|death|revival/ && $2 == 0 { exit 1 }' "$tmp/commons.counts"
check "the two_suns log has environment changes and poses" \
  awk '$1 ~ /environment|pose/ && $2 == 0 { exit 1 }' "$tmp/suns.counts"

check "the (1+1) log has evaluations, champions and restarts" \
  awk '$1 ~ /evaluation|champion|restart/ && $2 == 0 { exit 1 }' "$tmp/opo.counts"
opo() { sqlite3 -batch -noheader "$tmp/opo.sqlite" "$1"; }
check "sqlite3: one evaluation per robot and evaluation" \
  test "$(opo "SELECT count(*) FROM evaluations")" = 90
check "sqlite3: every challenger's parent was a champion (a root or a winner)" \
  test "$(opo "SELECT count(*) FROM births WHERE cause = 'selection' AND parent NOT IN
    (SELECT genome FROM champions UNION SELECT genome FROM births WHERE parent IS NULL)")" = 0
check "sqlite3: a champion's fitness is its challenger evaluation's" \
  test "$(opo "SELECT count(*) FROM champions c JOIN evaluations e USING (genome)
    WHERE e.role = 'challenger' AND e.fitness = c.fitness")" = "$(opo "SELECT count(*) FROM champions")"
check "sqlite3: (1+1) indicators: best >= mean, distinct champions never fall" \
  test "$(opo "SELECT count(*) FROM indicators a JOIN indicators b ON b.generation = a.generation + 1
    WHERE a.champion_fitness_best < a.champion_fitness_mean
       OR b.distinct_champions < a.distinct_champions")" = 0

db="$tmp/commons.sqlite"
sql() { sqlite3 -batch -noheader "$db" "$1"; }
for table in births receptions selections inactivity restarts deaths revivals harvests \
  environment_changes checkpoints poses lifetimes; do
  check "sqlite3: $table has an index on time" \
    test "$(sql "SELECT count(*) FROM pragma_index_list('$table') WHERE name = '${table}_time'")" = 1
done
for index in births_robot births_genome births_parent receptions_robot receptions_genome \
  selections_robot selections_chosen deaths_genome lifetimes_robot lifetimes_genome; do
  check "sqlite3: index $index exists" \
    test "$(sql "SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name = '$index'")" = 1
done
check "sqlite3: a lookup by genome uses its index" \
  grep -q "USING INDEX births_genome" <(sql "EXPLAIN QUERY PLAN SELECT * FROM births WHERE genome = 5")
check "sqlite3: the columns table has a row per column of every table" \
  test "$(sql "SELECT count(*) FROM columns")" = \
       "$(sql "SELECT count(*) FROM sqlite_master m, pragma_table_info(m.name) WHERE m.type = 'table'")"
check "sqlite3: every column has a meaning" \
  test "$(sql "SELECT count(*) FROM columns WHERE meaning IS NULL OR meaning = ''")" = 0
check "sqlite3: json_each reads a birth's weights, one per weight name" \
  test "$(sql "SELECT count(*) FROM json_each((SELECT weights FROM births LIMIT 1))")" = \
       "$(sql "SELECT count(*) FROM weight_names")"
check "sqlite3: the extinct commons run has generations without active robots" \
  test "$(sql "SELECT count(*) FROM indicators WHERE active_robots = 0")" -gt 0
check "sqlite3: a mean over no robots is NULL, not 0" \
  test "$(sql "SELECT count(*) FROM indicators WHERE active_robots = 0 AND mean_list_size IS NOT NULL")" = 0
check "indicators.csv: a mean over no robots is an empty field" \
  test "$(awk -F, '$3 == 0 && $4 != "" { n++ } END { print n + 0 }' "$tmp/commons/indicators.csv")" = 0
check "sqlite3: an initial genome's parent is NULL" \
  test "$(sql "SELECT count(*) FROM births WHERE cause = 'initial' AND parent IS NOT NULL")" = 0

run columns
check "docs/columns.md is what medea columns prints (regenerate: medea columns --out docs/columns.md)" \
  cmp -s "$tmp/stdout" docs/columns.md
check "the columns table holds the same columns as docs/columns.md" \
  test "$(sql "SELECT count(*) FROM columns")" = "$(grep -c '^| `' docs/columns.md)"

# Truncated: the readable prefix is exported, and the run table says so.
log="$tmp/commons/run.mlog"
head -c $(($(stat -c %s "$log") / 2)) "$log" > "$tmp/cut.mlog"
run export "$tmp/cut.mlog" --out "$tmp/cut.sqlite"
check "a truncated log exports with exit 0" code_is 0
check "a truncated log is noted" stderr_has "note: the log is truncated at offset"
check "the run table says truncated" \
  test "$(sqlite3 "$tmp/cut.sqlite" "SELECT log_end FROM run")" = truncated

# Failures leave no file that looks complete.
printf 'not a log' > "$tmp/bad.mlog"
run export "$tmp/bad.mlog" --out "$tmp/bad.sqlite" --csv "$tmp/bad.csv"
check "a file that is not a log exits 2" code_is 2
check "a file that is not a log is named" stderr_has "$tmp/bad.mlog"
check "a file that is not a log leaves no database" test ! -e "$tmp/bad.sqlite"
check "a file that is not a log leaves no CSV" test ! -e "$tmp/bad.csv/births.csv"
cp "$log" "$tmp/corrupt.mlog"
printf '\xff\xff\xff\xff' | dd of="$tmp/corrupt.mlog" bs=1 seek=$(($(stat -c %s "$log") / 2)) \
  conv=notrunc status=none
run export "$tmp/corrupt.mlog" --out "$tmp/corrupt.sqlite" --csv "$tmp/corrupt.csv"
check "a corrupt log exits 2" code_is 2
check "a corrupt log says where" stderr_has "corrupt log at byte"
check "a corrupt log leaves no database" test ! -e "$tmp/corrupt.sqlite"
check "a corrupt log leaves no CSV and no temporary file" \
  test -z "$(find "$tmp/corrupt.csv" -type f 2>/dev/null)"
check "a corrupt log leaves no CSV folder it created" test ! -e "$tmp/corrupt.csv"
run export "$tmp/corrupt.mlog" --csv "$tmp/new/csv/"
check "a corrupt log leaves none of the folders it created" test ! -e "$tmp/new"
mkdir "$tmp/kept"
run export "$tmp/corrupt.mlog" --csv "$tmp/kept"
check "a corrupt log leaves a CSV folder that was there" test -d "$tmp/kept"
check "a corrupt log leaves no temporary database" test -z "$(find "$tmp" -name 'corrupt.sqlite*')"
touch "$tmp/a_file"
run export "$log" --out "$tmp/a_file/run.sqlite"
check "an unwritable database exits 1" code_is 1
check "an unwritable database is named" stderr_has "$tmp/a_file/run.sqlite"
run columns --out "$tmp/nodir/columns.md"
check "columns into a missing folder exits 1" code_is 1
check "columns into a missing folder leaves nothing" test ! -e "$tmp/nodir"
run columns --help
check "columns --help says a file that cannot be written exits 1" stdout_has "Exit 0; 1 if"
run export "$log"
check "export without an output exits 2" code_is 2
check "export without an output says what to give" stderr_has "give --out FILE.sqlite, --csv DIR"

report export_cli_tests
