#include "cli/export_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <ostream>

#include "cli/file_output.h"
#include "replay/export_columns.h"
#include "replay/export_log.h"

namespace medea {
namespace {

// "births 1234, receptions 5678, ...": the tables with rows, in table order.
std::string RowCounts(const ExportSummary& summary) {
  std::string text;
  for (std::size_t t = 0; t < kExportTableCount; ++t) {
    if (summary.rows[t] == 0 || static_cast<ExportTable>(t) == ExportTable::kColumns) continue;
    text += fmt::format("{}{} {}", text.empty() ? "" : ", ", ExportTableSpecs()[t].name,
                        summary.rows[t]);
  }
  return text;
}

std::string Outputs(const ExportCommandOptions& options) {
  if (options.csv_dir.empty()) return options.out;
  const std::string csv = options.csv_dir + "/*.csv";
  return options.out.empty() ? csv : options.out + " and " + csv;
}

}  // namespace

int ExportCommand(const ExportCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.out.empty() && options.csv_dir.empty()) {
    err << "medea export: nothing to write: give --out FILE.sqlite, --csv DIR, or both\n";
    return 2;
  }
  ExportOptions exporting;
  exporting.log_path = options.log_path;
  exporting.sqlite_path = options.out;
  exporting.csv_dir = options.csv_dir;
  if (options.progress) {
    exporting.progress = [&err](std::uint64_t done, std::uint64_t total) {
      fmt::print(err, "\r\033[K[exporting: {:.0f}% of the log]", 100.0 * done / std::max<std::uint64_t>(total, 1));
      err.flush();
    };
  }
  const auto start = std::chrono::steady_clock::now();
  Result<ExportSummary> summary = ExportLog(exporting);
  if (options.progress) err << "\r\033[K";
  if (!summary) {
    fmt::print(err, "medea export: {}\n", summary.error());
    return 2;
  }
  if (!summary->write_error.empty()) {
    fmt::print(err, "medea export: {}\n", summary->write_error);
    return 1;
  }
  if (summary->status.end == LogEnd::kTruncated) {
    fmt::print(err, "medea export: {}: note: the log is truncated at offset {} ({}): the tables "
               "hold its {} events\n", options.log_path, summary->status.offset,
               summary->status.message, summary->status.events);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(out, "wrote {} in {:.1f} s: {}\n", Outputs(options), seconds, RowCounts(*summary));
  return 0;
}

int ColumnsCommand(const ColumnsCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string text = ColumnsMarkdown();
  if (options.out.empty()) {
    out << text;
    return 0;
  }
  return WriteFileWhole(options.out, text, "columns", err) ? 0 : 1;
}

}  // namespace medea
