// `medea export` and `medea columns`: thin wrappers over replay/export_log.h and
// replay/export_columns.h that write the tables and print what was written. Exit codes: 0
// written (a truncated log too, with a note), 1 an output could not be written (nothing left
// under its name), 2 bad input (a log that cannot be read or is corrupt, no output asked for).
#pragma once

#include <iosfwd>
#include <string>

namespace medea {

struct ExportCommandOptions {
  std::string log_path;
  std::string out;      // the SQLite database; empty: none
  std::string csv_dir;  // the folder of CSV files; empty: none
  bool progress = false;  // a status line on err (when it is a terminal)
};
int ExportCommand(const ExportCommandOptions& options, std::ostream& out, std::ostream& err);

struct ColumnsCommandOptions {
  std::string out;  // empty: stdout
};
int ColumnsCommand(const ColumnsCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
