#include "sweep/plot_final_positions.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "sweep/csv_table.h"
#include "sweep/plot_selection.h"
#include "sweep/summary_consensus.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_layout.h"
#include "sweep/sweep_status.h"

namespace medea {
namespace {

using Bins = std::array<std::uint64_t, kFinalPositionBins>;

// Numbers sort as numbers, anything else after them as text.
struct LevelOrder {
  bool operator()(const std::string& a, const std::string& b) const {
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a.c_str(), &end_a);
    const double y = std::strtod(b.c_str(), &end_b);
    const bool na = !a.empty() && *end_a == '\0';
    const bool nb = !b.empty() && *end_b == '\0';
    if (na && nb && x != y) return x < y;
    if (na != nb) return na;
    return a < b;
  }
};
using Levels = std::map<std::string, std::map<std::string, Bins, LevelOrder>, LevelOrder>;

Result<std::size_t> ParameterIndex(const PointsTable& points, const std::string& option,
                                   const std::string& name) {
  for (std::size_t i = 0; i < points.parameters.size(); ++i) {
    if (points.parameters[i] == name) return i;
  }
  std::string names;
  for (const std::string& p : points.parameters) names += (names.empty() ? "" : ", ") + p;
  return Error{fmt::format("{} {}: not an axis of the sweep; its axes are {}", option, name, names)};
}

// Adds the run's robots to `bins`; false when the run has no final_positions.csv.
Result<bool> AddRun(const std::filesystem::path& run_dir, std::size_t column, Bins* bins) {
  const std::filesystem::path path = run_dir / kFinalPositionsName;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line) || line != kFinalPositionsHeader) {
    return Error{fmt::format("{}: expected the header {}", path.string(), kFinalPositionsHeader)};
  }
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != 6) return Error{fmt::format("{}: expected 6 fields in: {}", path.string(), line)};
    const double value = std::strtod(fields[column].c_str(), nullptr);
    const int bin = std::clamp(static_cast<int>(std::floor(value / (100.0 / kFinalPositionBins))),
                               0, kFinalPositionBins - 1);
    ++(*bins)[bin];
  }
  return true;
}

std::string Quote(const std::string& text) {  // a gnuplot double-quoted string
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\\\"") : std::string(1, c);
  return q + "\"";
}

PlotFigure Draw(const Levels& levels, const std::string& x_name, const std::string& group_name,
                const std::string& y_name, std::size_t runs) {
  PlotFigure f;
  const double bin_width = 100.0 / kFinalPositionBins;
  f.data = fmt::format("# x_position {}_bin_centre share robots ({} runs)\n", y_name, runs);
  std::string tics;
  int position = 0;
  for (const auto& [group, columns] : levels) {
    for (const auto& [x, bins] : columns) {
      std::uint64_t total = 0;
      for (std::uint64_t c : bins) total += c;
      for (int b = 0; b < kFinalPositionBins; ++b) {
        const double share = total == 0 ? 0.0 : static_cast<double>(bins[b]) / total;
        f.data += fmt::format("{} {} {} {}\n", position, (b + 0.5) * bin_width, share, bins[b]);
      }
      const std::string label = group_name.empty() ? x : fmt::format("{}\\n{}", x, group);
      tics += fmt::format("{}{} {}", tics.empty() ? "" : ", ", Quote(label), position);
      ++position;
    }
    ++position;  // a gap between groups
  }
  f.title = fmt::format("final positions of every robot: {} ({} runs)", y_name, runs);
  f.setup = fmt::format(
      "set xlabel {}\nset ylabel {}\nset xtics ({}) scale 0\n"
      "set xrange [-0.5:{}]\nset yrange [0:100]\nset cblabel 'share of the robots of the column'\n"
      "set palette rgbformulae 30,31,32\nset cbrange [0:*]\nunset key\nunset grid\n",
      Quote(x_name + (group_name.empty() ? "" : " / " + group_name)),
      Quote(y_name + " (0..100)"), tics,
      std::max(0, position - 1) - 0.5);
  f.plot = fmt::format("plot data using 1:2:(0.5):({}):3 with boxxyerror fs solid 1.0 noborder "
                       "lc palette\n", bin_width / 2);
  return f;
}

// The runs of points.csv that --where keeps, as a collected table's columns (run_id, point_id,
// the axes, seed) and their directory; refused when an axis that is neither --x nor --group
// varies and is not pooled.
Result<CsvTable> ChosenRuns(const PointsTable& points, const std::string& path, const PlotOptions& o,
                            const std::string& x_name, const std::string& group_name) {
  CsvTable table;
  table.header = {"run_id", "point_id"};
  table.header.insert(table.header.end(), points.parameters.begin(), points.parameters.end());
  table.header.insert(table.header.end(), {"seed", "dir"});
  for (const PointsRow& row : points.rows) {
    std::vector<std::string> fields = {fmt::format("{}", row.run), fmt::format("{}", row.point)};
    fields.insert(fields.end(), row.values.begin(), row.values.end());
    fields.insert(fields.end(), {fmt::format("{}", row.seed), row.dir});
    table.rows.push_back(std::move(fields));
  }
  Result<std::vector<WhereFilter>> where = ParseWhereFilters(o.where);
  if (!where) return Error{where.error()};
  Result<CsvTable> kept = FilterRows(table, path, *where);
  if (!kept) return Error{kept.error()};
  if (Result<Ok> pooled = CheckNothingPooled(*kept, points.parameters, {x_name, group_name}, o.pool, true);
      !pooled) {
    return Error{pooled.error()};
  }
  return kept;
}

}  // namespace

Result<PlotFigure> FinalPositionsFigure(const std::string& points_path, const PlotOptions& o) {
  const std::filesystem::path file(points_path);
  if (file.filename() != kPointsName) {
    return Error{fmt::format("--kind {}: expected a sweep's {} (OUT/{}), got {}",
                             kFinalPositionsKind, kPointsName, kPointsName, points_path)};
  }
  if (o.y != "orientation" && o.y != "distance") {
    return Error{fmt::format("--kind {}: --y: expected orientation or distance, got {}",
                             kFinalPositionsKind, o.y)};
  }
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  Result<PointsTable> points = ReadPointsTable(dir.string());
  if (!points) return Error{points.error()};
  const std::string x_name = o.x.empty() ? "robots.count" : o.x;
  Result<std::size_t> x = ParameterIndex(*points, "--x", x_name);
  if (!x) return Error{x.error()};
  std::string group_name = o.group;
  std::optional<std::size_t> group;
  if (group_name.empty()) {
    if (ParameterIndex(*points, "--group", "medea.radio_radius")) group_name = "medea.radio_radius";
  }
  if (!group_name.empty()) {
    Result<std::size_t> g = ParameterIndex(*points, "--group", group_name);
    if (!g) return Error{g.error()};
    group = *g;
  }
  Result<CsvTable> chosen = ChosenRuns(*points, points_path, o, x_name, group_name);
  if (!chosen) return Error{chosen.error()};
  const std::size_t column = o.y == "orientation" ? 4 : 5;
  Levels levels;
  std::size_t runs = 0;
  for (const std::vector<std::string>& row : chosen->rows) {
    Bins& bins = levels[group ? row[2 + *group] : ""][row[2 + *x]];
    Result<bool> added = AddRun(dir / row.back(), column, &bins);
    if (!added) return Error{added.error()};
    runs += *added ? 1 : 0;
  }
  if (runs == 0) {
    return Error{fmt::format("no run of {} has a {}: run medea collect {} first",
                             dir.string(), kFinalPositionsName, dir.string())};
  }
  return Draw(levels, x_name, group_name, o.y, runs);
}

}  // namespace medea
