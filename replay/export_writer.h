// Where `medea export` puts its tables: a SQLite database (replay/export_sqlite.h) or a folder of
// CSV files (replay/export_csv.h), behind one interface so that one pass over a log feeds both.
//
// A writer is given every table's spec (replay/export_columns.h) when it is made, then rows by
// table index, then Finish and Publish. Nothing it writes looks complete before Publish: it
// writes under a temporary name, which Publish renames; a writer destroyed unpublished removes
// what it wrote. Two writers fed by one pass are both finished before either is published, so
// that one failing leaves neither.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "replay/export_columns.h"

namespace medea {

// One value of a row. Text views must stay valid until the Row call returns.
struct Cell {
  enum class Kind : std::uint8_t { kNull, kInteger, kReal, kText };
  Kind kind = Kind::kNull;
  std::int64_t integer = 0;
  double real = 0.0;
  std::string_view text;

  static Cell Null() { return {}; }
  static Cell Integer(std::int64_t v) { return {Kind::kInteger, v, 0.0, {}}; }
  // NaN (a mean over nothing) is missing.
  static Cell Real(double v) { return std::isnan(v) ? Cell{} : Cell{Kind::kReal, 0, v, {}}; }
  static Cell Text(std::string_view v) { return {Kind::kText, 0, 0.0, v}; }
};

class TableWriter {
 public:
  virtual ~TableWriter() = default;
  // REQUIRES: called once, before Row. Creates every table the writer was made with.
  virtual Result<Ok> Begin() = 0;
  // REQUIRES: cells.size() == ColumnCount of table number `table`. Errors (a full disk) are
  // remembered and returned by Finish; rows after one are dropped.
  virtual void Row(std::size_t table, std::span<const Cell> cells) = 0;
  // Finishes the tables (indexes, the last writes), still under the temporary name.
  virtual Result<Ok> Finish() = 0;
  // REQUIRES: Finish succeeded. Gives the output its final name.
  virtual Result<Ok> Publish() = 0;
};

// Calls `row` with the cells of the `columns` table (table_name, column_name, type, unit,
// meaning) for every column of `tables`: the data dictionary of a database.
template <typename RowFunction>
void ForEachDictionaryRow(std::span<const TableSpec> tables, RowFunction row) {
  for (const TableSpec& table : tables) {
    for (std::size_t c = 0; c < ColumnCount(table); ++c) {
      const ColumnSpec& column = ColumnAt(table, c);
      const Cell cells[] = {Cell::Text(table.name), Cell::Text(column.name),
                            Cell::Text(SqlTypeName(column.type)),
                            column.unit.empty() ? Cell::Null() : Cell::Text(column.unit),
                            Cell::Text(column.meaning)};
      row(std::span<const Cell>(cells));
    }
  }
}

}  // namespace medea
