#include "sweep/plot_selection.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace medea {
namespace {

std::string Joined(const std::vector<std::string>& items, std::size_t at_most = 8) {
  std::string text;
  for (std::size_t i = 0; i < items.size() && i < at_most; ++i) text += (i ? ", " : "") + items[i];
  if (items.size() > at_most) text += fmt::format(", ... ({} values)", items.size());
  return text;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

bool ParseFiniteNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

Result<WhereFilter> ParseWhere(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    return Error{fmt::format("--where {}: expected KEY=VALUE, e.g. --where medea.radio_radius=32", text)};
  }
  return WhereFilter{text.substr(0, eq), text.substr(eq + 1)};
}

Result<std::vector<WhereFilter>> ParseWhereFilters(const std::vector<std::string>& texts) {
  std::vector<WhereFilter> filters;
  for (const std::string& text : texts) {
    Result<WhereFilter> filter = ParseWhere(text);
    if (!filter) return Error{filter.error()};
    filters.push_back(*filter);
  }
  return filters;
}

bool SameValue(const std::string& a, const std::string& b) {
  double x = 0;
  double y = 0;
  if (ParseFiniteNumber(a, &x) && ParseFiniteNumber(b, &y)) return x == y;
  return a == b;
}

std::vector<std::string> ColumnLevels(const CsvTable& table, std::size_t column) {
  std::vector<std::string> levels;
  for (const auto& row : table.rows) levels.push_back(row[column]);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  double ignored = 0;
  const bool numeric = std::all_of(levels.begin(), levels.end(),
                                   [&](const std::string& l) { return ParseFiniteNumber(l, &ignored); });
  if (numeric) {
    std::stable_sort(levels.begin(), levels.end(), [](const std::string& a, const std::string& b) {
      return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
    });
  }
  return levels;
}

Result<std::size_t> FindColumn(const CsvTable& table, const std::string& path,
                               const std::string& flag, const std::string& name) {
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    if (table.header[i] == name) return i;
  }
  return Error{fmt::format("{}: {} {}: no such column; the table has {}", path, flag, name,
                           Joined(table.header, table.header.size()))};
}

std::vector<std::string> TableAxes(const CsvTable& table) {
  const auto& h = table.header;
  if (h.size() < 3 || h[0] != "run_id" || h[1] != "point_id") return {};
  const auto seed = std::find(h.begin() + 2, h.end(), "seed");
  if (seed == h.end()) return {};
  return {h.begin() + 2, seed};
}

Result<CsvTable> FilterRows(const CsvTable& table, const std::string& path,
                            const std::vector<WhereFilter>& where) {
  CsvTable kept = table;
  for (const WhereFilter& w : where) {
    Result<std::size_t> column = FindColumn(kept, path, "--where", w.key);
    if (!column) return Error{column.error()};
    const std::vector<std::string> levels = ColumnLevels(kept, *column);
    std::erase_if(kept.rows, [&](const auto& row) { return !SameValue(row[*column], w.value); });
    if (kept.rows.empty()) {
      return Error{fmt::format("--where {}={}: no row has it; {} takes {}", w.key, w.value, w.key,
                               Joined(levels))};
    }
  }
  return kept;
}

Result<Ok> CheckNothingPooled(const CsvTable& table, const std::vector<std::string>& axes,
                              const std::vector<std::string>& shown,
                              const std::vector<std::string>& pooled, bool group_allowed) {
  for (const std::string& axis : axes) {
    if (Contains(shown, axis) || Contains(pooled, axis)) continue;
    const auto column = std::find(table.header.begin(), table.header.end(), axis);
    const std::vector<std::string> levels = ColumnLevels(table, column - table.header.begin());
    if (levels.size() < 2) continue;
    return Error{fmt::format(
        "the runs differ in {} ({}), which this figure does not show: choose one with --where "
        "{}={}, show it with {}--facet {}, or pool them on purpose with --pool {}",
        axis, Joined(levels), axis, levels.front(), group_allowed ? "--group " + axis + " or " : "",
        axis, axis)};
  }
  return Ok{};
}

std::vector<std::pair<std::string, CsvTable>> SplitByColumn(const CsvTable& table,
                                                            std::size_t column) {
  std::vector<std::pair<std::string, CsvTable>> parts;
  for (const std::string& level : ColumnLevels(table, column)) {
    CsvTable part{table.header, {}};
    for (const auto& row : table.rows) {
      if (row[column] == level) part.rows.push_back(row);
    }
    parts.emplace_back(level, std::move(part));
  }
  return parts;
}

std::string SelectionNote(const std::vector<WhereFilter>& where, const std::vector<std::string>& pooled) {
  std::string note;
  for (const WhereFilter& w : where) note += fmt::format("{}{}={}", note.empty() ? "where " : ", ", w.key, w.value);
  if (!pooled.empty()) note += fmt::format("{}pooled over {}", note.empty() ? "" : "; ", Joined(pooled));
  return note;
}

}  // namespace medea
