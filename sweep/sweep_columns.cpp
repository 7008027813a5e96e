#include "sweep/sweep_columns.h"

#include <fmt/format.h>

#include "replay/export_columns.h"
#include "scenario/scenario_keys.h"
#include "sweep/sweep_collect.h"

namespace medea {
namespace {

const ColumnSpec* IndicatorColumn(std::string_view name) {
  const TableSpec& indicators = ExportTableSpec(ExportTable::kIndicators);
  for (std::size_t c = 0; c < ColumnCount(indicators); ++c) {
    if (ColumnAt(indicators, c).name == name) return &ColumnAt(indicators, c);
  }
  return nullptr;
}

// A unit's name without its definition: "energy (1 per active step)" is "energy".
std::string ShortUnit(std::string_view unit) {
  const std::size_t bracket = unit.find(" (");
  return std::string(unit.substr(0, bracket));
}

}  // namespace

ColumnDescription DescribeSweepColumn(std::string_view table, const std::string& column) {
  if (column == "run_id") return {"", "the run's number in points.csv (0-based): the key of every table"};
  if (column == "point_id") return {"", "the number of the run's grid point in points.csv"};
  if (column == "seed") return {"", "the run's random seed"};
  if (column == "dir") return {"", "the run's directory, relative to the sweep's"};
  if (const NumericKey* key = FindNumericKey(column)) {
    return {std::string(key->unit),
            "the swept scenario key " + column + " (docs/scenario_format.md)"};
  }
  if (table == "runs") return {"", "the swept scenario key " + column + " (docs/scenario_format.md)"};
  if (column == "outcome") return {"", "survived or extinct (outcome.csv)"};
  if (column == "extinction_generation") {
    return {"generations",
            "the generation whose lifetimes ended with no genome left (the run's last generation "
            "with active robots, none of which received a genome); missing if it survived"};
  }
  if (column == "robots_with_genome_at_end") return {"robots", "robots carrying a genome when the run ended"};
  if (column == "mrca_generations") {
    return {"generations", "mean depth of the final population minus its MRCA's; missing without an MRCA"};
  }
  if (column == "mrca_theoretical_generations") {
    return {"generations", "time back to the MRCA of the final population / lifetime; missing without one"};
  }
  const ColumnSpec* indicator = IndicatorColumn(column);
  if (indicator == nullptr) return {"", "as in " + std::string(table) + ".csv"};
  if (table == "generations") return {std::string(indicator->unit), std::string(indicator->meaning)};
  return {std::string(indicator->unit),
          fmt::format("median over the run's last {} generations (where present) of: {}",
                      kSummaryLastGenerations, indicator->meaning)};
}

std::string SweepColumnLabel(const std::string& column) {
  if (column.find('.') != std::string::npos) {
    const NumericKey* key = FindNumericKey(column);
    if (key == nullptr || key->unit.empty()) return column;
    return fmt::format("{} [{}]", column, key->unit);
  }
  std::string words = column;
  for (char& c : words) c = c == '_' ? ' ' : c;
  const std::string unit = ShortUnit(DescribeSweepColumn("summary", column).unit);
  // "active robots" needs no "[robots]", nor "generation" "[generations]".
  const std::string last = words.substr(words.rfind(' ') + 1);
  if (unit.empty() || unit == last || unit == last + "s") return words;
  return fmt::format("{} [{}]", words, unit);
}

}  // namespace medea
