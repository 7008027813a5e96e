#include "cli/collect_sqlite_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "sweep/collect_sqlite.h"

namespace medea {

int CollectSqliteCommand(const std::string& dir, const std::string& table,
                         const std::string& summary, const std::string& sqlite_path,
                         std::ostream& out, std::ostream& err) {
  CollectSqliteOptions options;
  options.dir = dir;
  options.table_path = table;
  options.summary_path = summary;
  options.sqlite_path = sqlite_path;
  Result<CollectSqliteSummary> written = CollectSqlite(options);
  if (!written) {
    fmt::print(err, "medea collect: {}\n", written.error());
    return 1;
  }
  fmt::print(out, "wrote {}: runs {}, generations {}, summary {}\n", sqlite_path, written->runs,
             written->generations, written->summaries);
  return 0;
}

}  // namespace medea
