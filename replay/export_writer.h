// Where `medea export` puts its tables: a SQLite database (replay/export_sqlite.h) or a folder of
// CSV files (replay/export_csv.h), behind one interface so that one pass over a log feeds both.
//
// A writer is given every table's spec (replay/export_columns.h) up front, then rows, then
// Commit. Nothing it writes looks complete before Commit succeeds: it writes under a temporary
// name and renames at the end; a writer destroyed without a successful Commit removes what it
// wrote.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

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
  // REQUIRES: called once, before Row. Creates every table of ExportTableSpecs().
  virtual Result<Ok> Begin() = 0;
  // REQUIRES: cells.size() == ColumnCount of the table. Errors (a full disk) are remembered and
  // returned by Commit; rows after one are dropped.
  virtual void Row(ExportTable table, std::span<const Cell> cells) = 0;
  // Finishes the tables (indexes), then gives the output its final name.
  virtual Result<Ok> Commit() = 0;
};

}  // namespace medea
