#include "sweep/collect_sqlite.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <vector>

#include "replay/export_columns.h"
#include "replay/export_sqlite.h"
#include "replay/export_writer.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_columns.h"
#include "sweep/csv_table.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_status.h"

namespace medea {
namespace {

bool IsInteger(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && *end == '\0';
}

bool IsNumber(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

// INTEGER when every present value is an integer, REAL when every one is a number, else TEXT.
ColumnType InferType(const CsvTable& table, std::size_t column) {
  bool integers = true;
  bool numbers = true;
  for (const std::vector<std::string>& row : table.rows) {
    const std::string& v = row[column];
    if (v.empty()) continue;
    integers = integers && IsInteger(v);
    numbers = numbers && IsNumber(v);
  }
  return integers ? ColumnType::kInteger : numbers ? ColumnType::kReal : ColumnType::kText;
}

// One table of the database, from CSV text: the columns it keeps, their specs and the strings
// the specs point to (built in full before the specs, so that the views stay valid).
struct SqlTable {
  std::string name;
  std::string meaning;
  std::vector<std::size_t> source;  // CSV column of each kept column
  std::vector<ColumnType> types;
  std::vector<std::string> names, units, meanings;
  std::vector<ColumnSpec> columns;
  const CsvTable* csv = nullptr;
};

std::unique_ptr<SqlTable> MakeTable(std::string name, std::string meaning, const CsvTable& csv,
                                    const std::vector<std::string>& dropped) {
  auto table = std::make_unique<SqlTable>();
  table->name = std::move(name);
  table->meaning = std::move(meaning);
  table->csv = &csv;
  for (std::size_t c = 0; c < csv.header.size(); ++c) {
    if (std::find(dropped.begin(), dropped.end(), csv.header[c]) != dropped.end()) continue;
    const ColumnDescription d = DescribeSweepColumn(table->name, csv.header[c]);
    table->source.push_back(c);
    table->types.push_back(InferType(csv, c));
    table->names.push_back(csv.header[c]);
    table->units.push_back(d.unit);
    table->meanings.push_back(d.meaning);
  }
  for (std::size_t k = 0; k < table->names.size(); ++k) {
    const bool key = table->names[k] == "run_id" || table->names[k] == "point_id";
    table->columns.push_back(
        {table->names[k], table->types[k], table->units[k], table->meanings[k], key});
  }
  return table;
}

void WriteRows(const SqlTable& table, std::size_t index, TableWriter& writer) {
  std::vector<Cell> cells(table.columns.size());
  for (const std::vector<std::string>& row : table.csv->rows) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const std::string& v = row[table.source[k]];
      if (v.empty()) {
        cells[k] = Cell::Null();
      } else if (table.types[k] == ColumnType::kInteger) {
        cells[k] = Cell::Integer(std::strtoll(v.c_str(), nullptr, 10));
      } else if (table.types[k] == ColumnType::kReal) {
        cells[k] = Cell::Real(std::strtod(v.c_str(), nullptr));
      } else {
        cells[k] = Cell::Text(v);
      }
    }
    writer.Row(index, cells);
  }
}

CsvTable RunsTable(const PointsTable& points) {
  CsvTable runs;
  runs.header = {"run_id", "point_id", "seed"};
  runs.header.insert(runs.header.end(), points.parameters.begin(), points.parameters.end());
  runs.header.push_back("dir");
  for (const PointsRow& row : points.rows) {
    std::vector<std::string> fields = {fmt::format("{}", row.run), fmt::format("{}", row.point),
                                       fmt::format("{}", row.seed)};
    fields.insert(fields.end(), row.values.begin(), row.values.end());
    fields.push_back(row.dir);
    runs.rows.push_back(std::move(fields));
  }
  return runs;
}

}  // namespace

Result<CollectSqliteSummary> CollectSqlite(const CollectSqliteOptions& options) {
  Result<PointsTable> points = ReadPointsTable(options.dir);
  if (!points) return Error{points.error()};
  Result<CsvTable> generations = ReadCsv(options.table_path);
  if (!generations) return Error{generations.error()};
  Result<CsvTable> summary = ReadCsv(options.summary_path);
  if (!summary) return Error{summary.error()};
  const CsvTable runs = RunsTable(*points);

  // The axes and the seed live in `runs`; the other tables refer to it by run_id.
  std::vector<std::string> in_runs = points->parameters;
  in_runs.push_back("seed");
  std::vector<std::unique_ptr<SqlTable>> tables;
  tables.push_back(MakeTable("runs", "One row per run of the sweep (points.csv)", runs, {}));
  tables.push_back(MakeTable("generations", "One row per collected run and generation (table.csv)",
                             *generations, in_runs));
  tables.push_back(MakeTable("summary", "One row per collected run (summary.csv)", *summary, in_runs));
  std::vector<TableSpec> specs;
  for (const auto& t : tables) specs.push_back({t->name, t->meaning, false, t->columns});
  specs.push_back(ExportTableSpec(ExportTable::kColumns));

  std::unique_ptr<TableWriter> writer = MakeSqliteWriter(options.sqlite_path, specs);
  if (Result<Ok> ok = writer->Begin(); !ok) return Error{ok.error()};
  for (std::size_t t = 0; t < tables.size(); ++t) WriteRows(*tables[t], t, *writer);
  ForEachDictionaryRow(specs, [&](std::span<const Cell> cells) { writer->Row(tables.size(), cells); });
  if (Result<Ok> ok = writer->Finish(); !ok) return Error{ok.error()};
  if (Result<Ok> ok = writer->Publish(); !ok) return Error{ok.error()};
  return CollectSqliteSummary{runs.rows.size(), generations->rows.size(), summary->rows.size()};
}

}  // namespace medea
