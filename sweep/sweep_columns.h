// The data dictionary of a sweep's collected tables (points.csv's runs, table.csv's generations,
// summary.csv's summary): each column's unit and meaning, from the indicators' column specs
// (replay/export_columns.h) for the indicators, so that `medea collect --sqlite`'s columns table
// and `medea plot`'s axis labels say the same.
#pragma once

#include <string>
#include <string_view>

namespace medea {

struct ColumnDescription {
  std::string unit;  // empty when the value has none (an id, a name, a ratio)
  std::string meaning;
};

// `table` is runs, generations or summary; a column of none of them is described "as in
// TABLE.csv".
ColumnDescription DescribeSweepColumn(std::string_view table, const std::string& column);

// An axis label for a column of table.csv or summary.csv: its words (underscores as spaces) and
// its unit in brackets unless the words already name it, e.g. "altruism cost median [energy]",
// "mean list size [genomes]", "active robots". A scenario key (an axis of the sweep) stays as it
// is written, with the unit of its numeric key (src/scenario/scenario_keys.h), e.g.
// "medea.radio_radius [px]", "robots.count [robots]", "medea.alpha".
std::string SweepColumnLabel(const std::string& column);

}  // namespace medea
