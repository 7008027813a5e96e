// The data dictionary of `medea export` (docs/columns.md): every table an export writes, and
// every column's name, SQL type, unit and meaning, in one place. The exporters create their
// tables from it, `medea columns` prints it as docs/columns.md, and every database carries it as
// its `columns` table, so the three cannot disagree.
//
// Missing values are NULL in SQLite and an empty field in CSV (how pandas and R read them):
// "none" ids (a root's parent, an inactive robot's genome) and means over nothing.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "events/event.h"

namespace medea {

enum class ColumnType { kInteger, kReal, kText };
std::string_view SqlTypeName(ColumnType type);  // INTEGER, REAL, TEXT

struct ColumnSpec {
  std::string_view name;
  ColumnType type;
  std::string_view unit;     // empty when the value has none (an id, a name)
  std::string_view meaning;
  bool indexed = false;      // the export creates an index on it (time, robot and genome columns)
};

// The tables, in the order they are written. The event tables come first, in the order of the
// Event variant's alternatives, so that an event's table is its variant index.
enum class ExportTable : std::size_t {
  kBirths, kReceptions, kSelections, kInactivity, kRestarts, kDeaths, kRevivals, kHarvests,
  kEnvironmentChanges, kCheckpoints, kPoses, kLifetimes, kEvaluations, kChampions,
  kIndicators, kRun, kWeightNames, kColumns,
};
inline constexpr std::size_t kExportTableCount = 18;
static_assert(static_cast<std::size_t>(ExportTable::kChampions) + 1 == kEventKindCount,
              "one export table per event kind, in variant order");

struct TableSpec {
  std::string_view name;
  std::string_view meaning;
  // Event tables start with time, step and generation (kEventTimeColumns), then `own`.
  bool event_table = false;
  std::span<const ColumnSpec> own;
};

// time, step, generation: the columns every event table starts with.
std::span<const ColumnSpec> EventTimeColumns();

const TableSpec& ExportTableSpec(ExportTable table);
std::span<const TableSpec> ExportTableSpecs();
inline const TableSpec& EventTableSpec(const Event& event) {
  return ExportTableSpec(static_cast<ExportTable>(event.index()));
}

// Every column of a table, the time columns first for an event table. `index` is 0-based.
std::size_t ColumnCount(const TableSpec& table);
const ColumnSpec& ColumnAt(const TableSpec& table, std::size_t index);

// docs/columns.md: one Markdown table per exported table.
std::string ColumnsMarkdown();

}  // namespace medea
