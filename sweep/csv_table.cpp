#include "sweep/csv_table.h"

#include <fmt/format.h>

#include <fstream>

#include "sweep/sweep_file.h"

namespace medea {

Result<CsvTable> ReadCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot read " + path};
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) return Error{path + ": empty file, expected a CSV header"};
  table.header = SplitCsvLine(line);
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    table.rows.push_back(SplitCsvLine(line));
    if (table.rows.back().size() != table.header.size()) {
      return Error{fmt::format("{}:{}: expected {} fields, got {}", path, n, table.header.size(),
                               table.rows.back().size())};
    }
  }
  return table;
}

}  // namespace medea
