"""Reads `medea export`'s SQLite database and CSV folder with pandas, as a user would, and checks
them against `medea dump`'s counts and the run directory's indicators.csv.

  export_check.py DB CSV_DIR DUMP_COUNTS RUN_INDICATORS_CSV

DUMP_COUNTS has a line "KIND COUNT" per event kind (from `medea dump --kinds KIND | wc -l`).
Prints one line per failed check and exits 1 if any failed.
"""
import sqlite3
import sys

import numpy as np
import pandas as pd

TABLE_OF_KIND = {
    "birth": "births", "reception": "receptions", "selection": "selections",
    "inactive": "inactivity", "restart": "restarts", "death": "deaths", "revival": "revivals",
    "harvest": "harvests", "environment": "environment_changes", "checkpoint": "checkpoints",
    "pose": "poses", "lifetime": "lifetimes", "evaluation": "evaluations",
    "champion": "champions",
}

failures = []


def check(name, condition):
    if not condition:
        failures.append(name)
        print(f"FAILED: {name}", file=sys.stderr)


def read_csv(path):
    """As a user should: an empty field is missing (and nothing else is), doubles read exactly."""
    return pd.read_csv(path, keep_default_na=False, na_values=[""], float_precision="round_trip")


def same_values(a, b):
    """Equal column by column, a missing value equal only to a missing value."""
    if list(a.columns) != list(b.columns) or len(a) != len(b):
        return False
    for column in a.columns:
        x, y = a[column], b[column]
        if x.dtype == object or y.dtype == object:
            if not (x.fillna("<NA>").astype(str) == y.fillna("<NA>").astype(str)).all():
                return False
        elif not np.array_equal(x.to_numpy(float), y.to_numpy(float), equal_nan=True):
            return False
    return True


def main(db_path, csv_dir, counts_path, run_indicators_path):
    counts = dict(line.split() for line in open(counts_path))
    db = sqlite3.connect(db_path)
    tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
    dictionary = pd.read_sql("SELECT * FROM columns", db)
    check("the columns table names every table",
          sorted(tables) == sorted(dictionary.table_name.unique()))

    for table in tables:
        from_sql = pd.read_sql(f"SELECT * FROM {table}", db)
        from_csv = read_csv(f"{csv_dir}/{table}.csv")
        check(f"{table}: SQLite and CSV hold the same values", same_values(from_sql, from_csv))
        declared = [(r[1], r[2]) for r in db.execute(f"PRAGMA table_info({table})")]
        documented = list(dictionary[dictionary.table_name == table][["column_name", "type"]]
                          .itertuples(index=False, name=None))
        check(f"{table}: the columns table documents its columns, in order, with their types",
              declared == documented)

    for kind, table in TABLE_OF_KIND.items():
        n = len(pd.read_sql(f"SELECT * FROM {table}", db))
        check(f"{table} has a row per {kind} event ({n} against dump's {counts[kind]})",
              n == int(counts[kind]))

    births = pd.read_sql("SELECT * FROM births", db)
    roots = births.cause.isin(["initial", "restart"])
    check("a root's parent is missing (NULL), every other's is present",
          births.parent[roots].isna().all() and births.parent[~roots].notna().all())
    check("births carry step and generation",
          (births.step == births.time // 1000).all() and (births.generation >= 0).all())

    run = read_csv(run_indicators_path)
    exported = pd.read_sql("SELECT * FROM indicators", db)
    check("the indicators equal the run directory's indicators.csv",
          same_values(run, exported[run.columns]))
    check("the indicators' end_step is end_time / 1000",
          (exported.end_step * 1000 == exported.end_time).all())

    header = pd.read_sql("SELECT * FROM run", db)
    check("the run table has one row, from a complete log",
          len(header) == 1 and header.log_end[0] == "complete")
    check("the run table counts every event",
          int(header.events[0]) == sum(int(c) for c in counts.values()))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
