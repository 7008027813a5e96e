// The CSV side of `medea export --csv DIR`: one file per table of the data dictionary
// (replay/export_columns.h), DIR/<table>.csv, with a header line. Missing values are empty
// fields; text holding a comma, a quote or a line break is quoted (RFC 4180), as pandas and R
// read it. Each file is written as <table>.csv.partial and renamed when every table is complete.
#pragma once

#include <memory>
#include <string>

#include "replay/export_writer.h"

namespace medea {

// REQUIRES: `tables` (and the names they point to) outlive the writer.
std::unique_ptr<TableWriter> MakeCsvWriter(const std::string& directory,
                                           std::span<const TableSpec> tables);

}  // namespace medea
