// `medea collect DIR --sqlite FILE`: after collect has written its CSV tables, a thin wrapper
// over sweep/collect_sqlite.h that writes them into one SQLite database and says so. Exit 0
// written; 1 if the tables cannot be read or the database cannot be written (nothing is left
// under its name).
#pragma once

#include <iosfwd>
#include <string>

#include "sweep/sweep_collect.h"

namespace medea {

int CollectSqliteCommand(const CollectOptions& collect, const std::string& sqlite_path,
                         std::ostream& out, std::ostream& err);

}  // namespace medea
