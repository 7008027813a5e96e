// `medea collect DIR --sqlite FILE`: once collect has merged its CSV tables, and before it renames
// them into place, a thin wrapper over sweep/collect_sqlite.h that writes them into one SQLite
// database and says so. Exit 0 written; 1 if the tables cannot be read or the database cannot
// be written (nothing is left under its name, and collect then leaves its tables as they were).
#pragma once

#include <iosfwd>
#include <string>

namespace medea {

// `table` and `summary` are the tables as collect wrote them (under their temporary names).
int CollectSqliteCommand(const std::string& dir, const std::string& table,
                         const std::string& summary, const std::string& sqlite_path,
                         std::ostream& out, std::ostream& err);

}  // namespace medea
