// `medea export`: a log's events as tidy tables (one per event kind), with the run's header, its
// indicators (computed from the events by the code that writes indicators.csv during a run), the
// names of the controller's weights and the data dictionary, into a SQLite database, a folder of
// CSV files, or both, in one pass over the log. Every table is described column by column in
// replay/export_columns.h (docs/columns.md).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "common/result.h"
#include "events/log_reader.h"
#include "replay/export_columns.h"

namespace medea {

struct ExportOptions {
  std::string log_path;
  std::string sqlite_path;  // empty: no database
  std::string csv_dir;      // empty: no CSV files
  // Called after each frame of the log with the bytes read so far and the log's size.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
};

struct ExportSummary {
  LogStatus status;  // complete or truncated (a truncated log exports its readable prefix)
  std::array<std::uint64_t, kExportTableCount> rows{};
  // Set when an output could not be written (a full disk, a folder that cannot be created):
  // nothing is left under the outputs' final names then.
  std::string write_error;
};

// Fails (bad input), leaving no output, when the log cannot be opened or is corrupt.
Result<ExportSummary> ExportLog(const ExportOptions& options);

}  // namespace medea
