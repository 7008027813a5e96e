// The SQLite side of `medea export`: one database file with every table of the data dictionary
// (replay/export_columns.h), written for speed (one transaction, a prepared insert per table, no
// journal, indexes built after the rows) and under a temporary name, renamed to `path` only when
// it is complete.
#pragma once

#include <memory>
#include <string>

#include "replay/export_writer.h"

namespace medea {

// REQUIRES: `tables` (and the names they point to) outlive the writer.
std::unique_ptr<TableWriter> MakeSqliteWriter(const std::string& path,
                                              std::span<const TableSpec> tables);

}  // namespace medea
