// `medea collect DIR --sqlite FILE`: a sweep's collected tables in one SQLite database
// (docs/sweeps.md), after `medea collect` has written table.csv and summary.csv:
//
//   runs         one row per run of points.csv: run_id, point_id, seed, every axis (a column
//                named by its scenario key), dir;
//   generations  table.csv keyed by run_id (and point_id): one row per run and generation, the
//                indicators of the run's indicators.csv;
//   summary      summary.csv keyed the same way: one row per collected run;
//   columns      the data dictionary of these tables (replay/export_columns.h).
//
// The axes and the seed are in `runs` only (join on run_id). Column types come from the values
// (INTEGER when every value is an integer, REAL when every value is a number, else TEXT); empty
// fields are NULL. The database is written under a temporary name and renamed when complete.
#pragma once

#include <string>

#include "common/result.h"

namespace medea {

struct CollectSqliteOptions {
  std::string dir;           // the sweep's output directory (points.csv)
  std::string table_path;    // table.csv as medea collect wrote it
  std::string summary_path;  // summary.csv likewise
  std::string sqlite_path;   // the database to write
};

struct CollectSqliteSummary {
  std::size_t runs = 0;
  std::size_t generations = 0;
  std::size_t summaries = 0;
};

Result<CollectSqliteSummary> CollectSqlite(const CollectSqliteOptions& options);

}  // namespace medea
