#!/usr/bin/env bash
# End-to-end checks of `medea collect --sqlite` with the real clients: pandas reads the database
# and the CSV tables, whose rows and values must agree, keyed by run_id; sqlite3 checks the
# runs table, the indexes and the data dictionary.
#   tests/sweep/collect_sqlite_tests.sh PATH/TO/medea
# Prints "N passed, M failed" and exits non-zero if anything failed.
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source tests/lib/checks.sh
python=/usr/bin/python3  # Debian's, with python3-pandas

sed -e "s#^scenario = .*#scenario = \"$(pwd)/scenarios/two_suns.toml\"#" \
    -e "s#^out = .*#out = \"$tmp/tiny\"#" sweeps/tiny.toml > "$tmp/tiny.toml"
"$medea" sweep "$tmp/tiny.toml" --jobs 2 > /dev/null 2>&1
run collect "$tmp/tiny" --sqlite "$tmp/tiny.sqlite"
check "collect --sqlite exits 0" code_is 0
check "collect --sqlite says what it wrote" stdout_has "wrote $tmp/tiny.sqlite: runs 4, generations 12, summary 4"
check "the CSV tables start with run_id and point_id" \
  grep -q '^run_id,point_id,robots.count,medea.radio_radius,seed,generation,' "$tmp/tiny/table.csv"
check "the summary starts with run_id and point_id" \
  grep -q '^run_id,point_id,robots.count,medea.radio_radius,seed,outcome,' "$tmp/tiny/summary.csv"
check "no temporary database is left" test -z "$(find "$tmp" -name '*.partial*')"

check "pandas: the database and the CSV tables agree, keyed by run_id" "$python" - "$tmp" <<'PY'
import sqlite3, sys
import numpy as np, pandas as pd
tmp = sys.argv[1]
db = sqlite3.connect(f"{tmp}/tiny.sqlite")
read = lambda name: pd.read_csv(f"{tmp}/tiny/{name}.csv", keep_default_na=False, na_values=[""],
                                float_precision="round_trip")
runs = pd.read_sql("SELECT * FROM runs", db)
points = pd.read_csv(f"{tmp}/tiny/points.csv")
assert list(runs.run_id) == list(points.run) and list(runs.point_id) == list(points.point)
assert list(runs.columns) == ["run_id", "point_id", "seed", "robots.count", "medea.radio_radius", "dir"]
for sql_name, csv_name in [("generations", "table"), ("summary", "summary")]:
    joined = pd.read_sql(f"SELECT * FROM {sql_name} JOIN runs USING (run_id, point_id)", db)
    csv = read(csv_name)
    assert len(joined) == len(csv), (sql_name, len(joined), len(csv))
    joined = joined.sort_values(["run_id"] + (["generation"] if "generation" in csv else []))
    csv = csv.sort_values(["run_id"] + (["generation"] if "generation" in csv else []))
    for column in csv.columns:
        a, b = joined[column].to_numpy(), csv[column].to_numpy()
        if a.dtype == object or b.dtype == object:
            assert (pd.Series(a).fillna("").astype(str) == pd.Series(b).fillna("").astype(str)).all(), column
        else:
            assert np.array_equal(a.astype(float), b.astype(float), equal_nan=True), column
PY

sql() { sqlite3 -batch -noheader "$tmp/tiny.sqlite" "$1"; }
check "sqlite3: the axes are typed by their values" \
  test "$(sql "SELECT type FROM pragma_table_info('runs') WHERE name = 'medea.radio_radius'")" = REAL
check "sqlite3: generations and summary are indexed by run_id" \
  test "$(sql "SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name IN ('generations_run_id', 'summary_run_id')")" = 2
check "sqlite3: the columns table documents every column" \
  test "$(sql "SELECT count(*) FROM columns")" = \
       "$(sql "SELECT count(*) FROM sqlite_master m, pragma_table_info(m.name) WHERE m.type = 'table'")"
check "sqlite3: the indicator columns carry the dictionary's meaning" \
  test "$(sql "SELECT unit FROM columns WHERE table_name = 'generations' AND column_name = 'end_time'")" = \
       "time units (1000 per step)"

run collect "$tmp/tiny" --sqlite "$tmp/missing_dir/x.sqlite"
check "an unwritable database exits 1" code_is 1
check "an unwritable database is named" stderr_has "$tmp/missing_dir/x.sqlite"
check "an unwritable database leaves nothing" test ! -e "$tmp/missing_dir/x.sqlite"
check "an unwritable database leaves the tables as they were" \
  test "$(wc -l < "$tmp/tiny/table.csv")" = 13 -a "$(wc -l < "$tmp/tiny/summary.csv")" = 5

# A collect that fails part way (a run's table cut short) leaves the tables and the database an
# earlier collect wrote, and no temporary file; with no earlier ones, it leaves none.
cp "$tmp/tiny/table.csv" "$tmp/table.before"
cp "$tmp/tiny/summary.csv" "$tmp/summary.before"
cp "$tmp/tiny.sqlite" "$tmp/sqlite.before"
cp -r "$tmp/tiny" "$tmp/cut"
sed -i '$d' "$tmp"/tiny/runs/1-*/seed-2/indicators.csv
run collect "$tmp/tiny" --no-consensus --sqlite "$tmp/tiny.sqlite"
check "a damaged run stops collect (exit 1)" code_is 1
check "a damaged run is named" stderr_has "indicators.csv: 2 rows, but the run ended"
check "a failed collect leaves table.csv as it was" cmp -s "$tmp/table.before" "$tmp/tiny/table.csv"
check "a failed collect leaves summary.csv as it was" \
  cmp -s "$tmp/summary.before" "$tmp/tiny/summary.csv"
check "a failed collect leaves the database as it was" \
  cmp -s "$tmp/sqlite.before" "$tmp/tiny.sqlite"
check "a failed collect leaves no temporary file" test -z "$(find "$tmp" -name '*.partial*')"
rm "$tmp/cut/table.csv" "$tmp/cut/summary.csv"
sed -i '$d' "$tmp"/cut/runs/0-*/seed-1/indicators.csv
run collect "$tmp/cut" --no-consensus
check "a damaged first run stops collect (exit 1)" code_is 1
check "a failed collect without earlier tables leaves none" \
  test ! -e "$tmp/cut/table.csv" -a ! -e "$tmp/cut/summary.csv"

report "collect --sqlite tests"
