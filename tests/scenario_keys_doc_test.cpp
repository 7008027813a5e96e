// docs/scenario_format.md's key tables give every numeric key the unit of the code's table
// (scenario/scenario_keys.h), which axis labels show: the two must not drift apart.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "scenario/scenario_keys.h"

namespace medea {
namespace {

std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::size_t start = 1;
  for (std::size_t bar = row.find('|', start); bar != std::string::npos;
       start = bar + 1, bar = row.find('|', start)) {
    std::string cell = row.substr(start, bar - start);
    const std::size_t first = cell.find_first_not_of(' ');
    const std::size_t last = cell.find_last_not_of(' ');
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return cells;
}

// The section a heading opens ("### `[medea]`" is "medea."), or nothing.
bool SectionOf(const std::string& line, std::string* prefix) {
  if (line.rfind("### Top level", 0) == 0) {
    *prefix = "";
    return true;
  }
  if (line.rfind("Each `[[world.obstacle]]` entry", 0) == 0) {
    *prefix = "world.obstacle.";
    return true;
  }
  if (line.rfind("### `[", 0) == 0) {
    const std::size_t close = line.find(']');
    *prefix = line.substr(6, close - 6) + ".";
    return true;
  }
  return false;
}

// Every key path of the doc's key tables with the text of its unit column.
std::map<std::string, std::string> DocumentedUnits() {
  std::ifstream doc(std::string(MEDEA_SOURCE_DIR) + "/docs/scenario_format.md");
  REQUIRE(doc);
  std::map<std::string, std::string> units;
  std::string prefix;
  std::size_t key_column = 0;
  std::size_t unit_column = 0;
  bool in_table = false;
  for (std::string line; std::getline(doc, line);) {
    if (SectionOf(line, &prefix)) continue;
    if (line.rfind("| key |", 0) == 0) {
      const std::vector<std::string> header = Cells(line);
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "unit") unit_column = c;
      }
      in_table = unit_column != key_column;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| ", 0) != 0) {
      in_table = false;
      continue;
    }
    const std::vector<std::string> cells = Cells(line);
    REQUIRE(cells.size() > unit_column);
    std::string key = cells[key_column];
    if (key.size() > 2 && key.front() == '`') key = key.substr(1, key.size() - 2);
    units[prefix + key] = cells[unit_column];
  }
  return units;
}

TEST_CASE("the scenario format's tables give every numeric key the code's unit") {
  const std::map<std::string, std::string> documented = DocumentedUnits();
  for (const NumericKey& key : ScenarioNumericKeys()) {
    INFO(key.path);
    const auto row = documented.find(std::string(key.path));
    REQUIRE(row != documented.end());
    CHECK(row->second == key.unit);
  }
  CHECK(NumericKeyOf("medea.radio_radius").unit == "px");
  CHECK(NumericKeyOf("reality_gap.dropout_per_minute").unit == "per minute");
  CHECK(FindNumericKey("medea.selection") == nullptr);
}

}  // namespace
}  // namespace medea
