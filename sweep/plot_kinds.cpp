#include "sweep/plot_kinds.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "replay/indicators.h"
#include "sweep/plot_palette.h"
#include "sweep/plot_selection.h"
#include "sweep/plot_stats.h"
#include "sweep/sweep_columns.h"

namespace medea {
namespace {

std::string Num(double v) { return fmt::format("{}", v); }

std::string ColourOf(const PlotInput& in, const std::string& level) {
  const auto it = in.colours.find(level);
  return it == in.colours.end() ? "#0072b2" : it->second;
}

// "n = 4 runs" or, when the points of a line have different counts, "n = 3 to 4 runs".
std::string RunsNote(std::size_t least, std::size_t most, const char* per) {
  if (least == most) return fmt::format("n = {} run{}{}", most, most == 1 ? "" : "s", per);
  return fmt::format("n = {} to {} runs{}", least, most, per);
}

std::string Joined(const std::vector<std::string>& parts) {
  std::string text = "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) text += parts[i] + (i + 1 < parts.size() ? ", \\\n     " : "\n");
  return text;
}

struct Columns {
  std::size_t x = 0;
  std::size_t y = 0;
  std::optional<std::size_t> group;
};

Result<Columns> FindColumns(const PlotInput& in, bool with_y) {
  const PlotOptions& o = in.options;
  Columns c;
  Result<std::size_t> x = FindColumn(in.table, in.path, "--x", o.x);
  if (!x) return Error{x.error()};
  c.x = *x;
  if (with_y) {
    Result<std::size_t> y = FindColumn(in.table, in.path, "--y", o.y);
    if (!y) return Error{y.error()};
    c.y = *y;
  }
  if (!o.group.empty()) {
    Result<std::size_t> g = FindColumn(in.table, in.path, "--group", o.group);
    if (!g) return Error{g.error()};
    c.group = *g;
  }
  return c;
}

std::vector<std::string> GroupLevels(const PlotInput& in, const Columns& c) {
  return c.group ? ColumnLevels(in.table, *c.group) : std::vector<std::string>{""};
}

bool InGroup(const std::vector<std::string>& row, const Columns& c, const std::string& level) {
  return !c.group || row[*c.group] == level;
}

// The span of a numeric column's values; 1 when it has one value or is not numeric.
double Span(const CsvTable& table, std::size_t column) {
  const std::vector<std::string> levels = ColumnLevels(table, column);
  double low = 0;
  double high = 0;
  if (levels.empty() || !ParseFiniteNumber(levels.front(), &low) || !ParseFiniteNumber(levels.back(), &high)) return 1;
  return high > low ? high - low : 1;
}

}  // namespace

std::string GnuplotQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

Result<PlotFigure> OverGenerationsFigure(const PlotInput& in) {
  const PlotOptions& o = in.options;
  Result<Columns> c = FindColumns(in, true);
  if (!c) return Error{c.error()};
  PlotFigure f;
  std::vector<std::string> bands;
  std::vector<std::string> lines;
  const std::vector<std::string> groups = GroupLevels(in, *c);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    std::map<double, std::vector<double>> by_x;
    for (const auto& row : in.table.rows) {
      double xv = 0;
      double yv = 0;
      if (InGroup(row, *c, groups[i]) && ParseFiniteNumber(row[c->x], &xv) && ParseFiniteNumber(row[c->y], &yv)) {
        by_x[xv].push_back(yv);
      }
    }
    f.data += fmt::format("# {}\n# {} median q1 q3 runs\n", c->group ? o.group + "=" + groups[i] : "all runs", o.x);
    std::size_t least = by_x.empty() ? 0 : SIZE_MAX;
    std::size_t most = 0;
    for (auto& [xv, ys] : by_x) {
      least = std::min(least, ys.size());
      most = std::max(most, ys.size());
      f.data += fmt::format("{} {} {} {} {}\n", Num(xv), Num(Quantile(ys, 0.5)), Num(Quantile(ys, 0.25)),
                            Num(Quantile(ys, 0.75)), ys.size());
    }
    f.data += "\n\n";
    const std::string colour = ColourOf(in, groups[i]);
    const std::string what = c->group ? o.group + " = " + groups[i] : "median";
    bands.push_back(fmt::format("data index {} using 1:3:4 with filledcurves lc rgb '{}' fs transparent "
                                "solid 0.2 noborder notitle", i, colour));
    lines.push_back(fmt::format("data index {} using 1:2 with lines lw 2 lc rgb '{}' title {}", i, colour,
                                GnuplotQuoted(fmt::format("{} ({})", what, RunsNote(least, most, "")))));
  }
  bands.insert(bands.end(), lines.begin(), lines.end());
  f.title = SweepColumnLabel(o.y) + ": median across runs, band: quartiles";
  f.setup = fmt::format("set xlabel {}\nset ylabel {}\n", GnuplotQuoted(SweepColumnLabel(o.x)),
                        GnuplotQuoted(SweepColumnLabel(o.y)));
  f.plot = Joined(bands);
  return f;
}

Result<PlotFigure> SuccessFigure(const PlotInput& in) {
  const PlotOptions& o = in.options;
  Result<Columns> c = FindColumns(in, false);
  if (!c) return Error{c.error()};
  Result<std::size_t> outcome = FindColumn(in.table, in.path, "(summary table)", "outcome");
  if (!outcome) return Error{outcome.error() + " (give it summary.csv from medea collect)"};
  PlotFigure f;
  std::vector<std::string> plots;
  const std::vector<std::string> groups = GroupLevels(in, *c);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    std::map<double, std::pair<std::uint64_t, std::uint64_t>> by_x;  // survived, runs
    for (const auto& row : in.table.rows) {
      double xv = 0;
      if (!InGroup(row, *c, groups[i]) || !ParseFiniteNumber(row[c->x], &xv)) continue;
      by_x[xv].first += row[*outcome] == "survived" ? 1 : 0;
      by_x[xv].second += 1;
    }
    f.data += fmt::format("# {}\n# {} success_rate survived runs wilson95_low wilson95_high\n",
                          c->group ? o.group + "=" + groups[i] : "all runs", o.x);
    std::size_t least = by_x.empty() ? 0 : SIZE_MAX;
    std::size_t most = 0;
    for (const auto& [xv, counts] : by_x) {
      const auto [survived, runs] = counts;
      least = std::min<std::size_t>(least, runs);
      most = std::max<std::size_t>(most, runs);
      const Interval ci = WilsonInterval(survived, runs);
      f.data += fmt::format("{} {} {} {} {} {}\n", Num(xv), Num(static_cast<double>(survived) / runs),
                            survived, runs, Num(ci.low), Num(ci.high));
    }
    f.data += "\n\n";
    const std::string what = c->group ? o.group + " = " + groups[i] : "all runs";
    // Lines side by side by a hair, so that error bars at the same x do not hide each other.
    const double dodge = (static_cast<double>(i) - (groups.size() - 1) / 2.0) * 0.012;
    plots.push_back(fmt::format("data index {} using ($1 + {:.4g} * x_span):2:5:6 with yerrorlines lw 2 pt 7 "
                                "ps 0.6 lc rgb '{}' title {}",
                                i, dodge, ColourOf(in, groups[i]),
                                GnuplotQuoted(fmt::format("{} ({})", what, RunsNote(least, most, " each")))));
  }
  f.title = "success rate, bars: 95% Wilson intervals";
  f.setup = fmt::format("set xlabel {}\nset ylabel 'share of runs that survived'\n"
                        "set yrange [0:1.05]\nset offsets graph 0.03, graph 0.03, 0, 0\nx_span = {}\n",
                        GnuplotQuoted(SweepColumnLabel(o.x)), Num(Span(in.table, c->x)));
  f.plot = Joined(plots);
  return f;
}

Result<PlotFigure> BoxFigure(const PlotInput& in) {
  const PlotOptions& o = in.options;
  Result<Columns> c = FindColumns(in, true);
  if (!c) return Error{c.error()};
  PlotFigure f;
  f.data = fmt::format("# position {} min q1 median q3 max runs\n", o.x);
  std::string points = fmt::format("# position_jittered {} {}\n", o.x, o.y);
  std::size_t most = 0;
  const std::vector<std::string> levels = ColumnLevels(in.table, c->x);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    std::vector<double> ys;
    for (const auto& row : in.table.rows) {
      double yv = 0;
      if (row[c->x] == levels[i] && ParseFiniteNumber(row[c->y], &yv)) ys.push_back(yv);
    }
    if (ys.empty()) continue;
    most = std::max(most, ys.size());
    // A fixed spread, so that the same table draws the same figure.
    for (std::size_t k = 0; k < ys.size(); ++k) {
      points += fmt::format("{} \"{}\" {}\n", Num(i + 0.04 * (static_cast<double>(k % 7) - 3)), levels[i], Num(ys[k]));
    }
    const auto [lo, hi] = std::minmax_element(ys.begin(), ys.end());
    const double min = *lo;
    const double max = *hi;
    f.data += fmt::format("{} \"{}\" {} {} {} {} {} {}\n", i, levels[i], Num(min), Num(Quantile(ys, 0.25)),
                          Num(Quantile(ys, 0.5)), Num(Quantile(ys, 0.75)), Num(max), ys.size());
  }
  f.data += "\n\n" + points;
  f.title = SweepColumnLabel(o.y) + " by " + o.x;
  f.setup = fmt::format("set xlabel {}\nset ylabel {}\nset boxwidth 0.5\nset xrange [-0.75:{}]\n"
                        "set offsets 0, 0, graph 0.1, graph 0.05\nset style fill solid 0.25\n",
                        GnuplotQuoted(SweepColumnLabel(o.x)), GnuplotQuoted(SweepColumnLabel(o.y)),
                        Num(static_cast<double>(levels.size()) - 0.25));
  std::vector<std::string> plots = {
      "data index 0 using 1:4:3:7:6:xticlabels(2) with candlesticks whiskerbars 0.5 lc rgb '#0072b2' "
      "title 'box: quartiles, whiskers: min to max'",
      "data index 0 using 1:5:5:5:5 with candlesticks lc rgb 'black' lw 2 title 'median'",
      "data index 0 using 1:7:(sprintf('n=%d', $8)) with labels offset 0,0.8 notitle"};
  if (most <= kBoxPointsUpTo) {
    plots.push_back("data index 1 using 1:3 with points pt 7 ps 0.45 lc rgb '#80000000' title 'runs'");
  }
  f.plot = Joined(plots);
  return f;
}

}  // namespace medea
