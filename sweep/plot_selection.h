// Which rows of a collected table a figure of `medea plot` shows (docs/sweeps.md): `--where
// KEY=VALUE` keeps the rows whose KEY equals VALUE (as numbers when both are numbers, so 16
// matches 16.0), `--facet KEY` draws one panel per value of KEY, and a figure never pools over
// an axis of the sweep silently: an axis that still takes several values and that the figure
// does not show (as --x, --group or --facet) is refused, unless the user pools it on purpose
// with `--pool KEY`, which the figure's title then says.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/result.h"
#include "sweep/csv_table.h"

namespace medea {

struct WhereFilter {
  std::string key;
  std::string value;
};

// "KEY=VALUE" (the value may be empty); anything else is an error naming the flag.
Result<WhereFilter> ParseWhere(const std::string& text);

// Each of --where's values.
Result<std::vector<WhereFilter>> ParseWhereFilters(const std::vector<std::string>& texts);

// A finite number written as the whole of `text` (no trailing characters).
bool ParseFiniteNumber(const std::string& text, double* value);

// Text equality, or numeric equality when both parse as finite numbers.
bool SameValue(const std::string& a, const std::string& b);

// Distinct values of a column, numerically sorted if they are all numbers, else as text.
std::vector<std::string> ColumnLevels(const CsvTable& table, std::size_t column);

// The index of `name` in the header, or an error naming the flag and listing the columns.
Result<std::size_t> FindColumn(const CsvTable& table, const std::string& path,
                               const std::string& flag, const std::string& name);

// The sweep's axes in a collected table: the columns between point_id and seed (both
// table.csv and summary.csv start run_id, point_id, AXES..., seed). None for another table.
std::vector<std::string> TableAxes(const CsvTable& table);

// The rows that pass every filter; an unknown key or a filter that keeps no row is an error
// (the latter lists the values the key takes).
Result<CsvTable> FilterRows(const CsvTable& table, const std::string& path,
                            const std::vector<WhereFilter>& where);

// Refuses, naming the first axis in `axes` that takes several values in `table` and is
// neither in `shown` nor in `pooled`, and how to choose it. `group_allowed`: the message
// offers --group too.
Result<Ok> CheckNothingPooled(const CsvTable& table, const std::vector<std::string>& axes,
                              const std::vector<std::string>& shown,
                              const std::vector<std::string>& pooled, bool group_allowed);

// One table per value of `column`, in ColumnLevels order.
std::vector<std::pair<std::string, CsvTable>> SplitByColumn(const CsvTable& table,
                                                            std::size_t column);

// "where K=V, K2=V2; pooled over P" for a title (empty when there is nothing to say).
std::string SelectionNote(const std::vector<WhereFilter>& where, const std::vector<std::string>& pooled);

}  // namespace medea
