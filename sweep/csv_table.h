// A CSV file of the sweep's own tables (points.csv, table.csv, summary.csv) read whole: its
// header and rows as fields (sweep_file.h's SplitCsvLine), every row as wide as the header.
#pragma once

#include <string>
#include <vector>

#include "common/result.h"

namespace medea {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// Blank lines are skipped; an unreadable or empty file, or a row of another width, is an error
// naming the file (and the line).
Result<CsvTable> ReadCsv(const std::string& path);

}  // namespace medea
