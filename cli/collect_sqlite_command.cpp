#include "cli/collect_sqlite_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <ostream>

#include "sweep/collect_sqlite.h"

namespace medea {

int CollectSqliteCommand(const CollectOptions& collect, const std::string& sqlite_path,
                         std::ostream& out, std::ostream& err) {
  const std::filesystem::path root(collect.dir);
  CollectSqliteOptions options;
  options.dir = collect.dir;
  options.table_path = collect.table_path.empty() ? (root / "table.csv").string() : collect.table_path;
  options.summary_path =
      collect.summary_path.empty() ? (root / "summary.csv").string() : collect.summary_path;
  options.sqlite_path = sqlite_path;
  Result<CollectSqliteSummary> summary = CollectSqlite(options);
  if (!summary) {
    fmt::print(err, "medea collect: {}\n", summary.error());
    return 1;
  }
  fmt::print(out, "wrote {}: runs {}, generations {}, summary {}\n", sqlite_path, summary->runs,
             summary->generations, summary->summaries);
  return 0;
}

}  // namespace medea
