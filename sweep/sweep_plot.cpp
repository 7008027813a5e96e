#include "sweep/sweep_plot.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>

#include "replay/indicators.h"
#include "sweep/child_process.h"
#include "sweep/plot_final_positions.h"
#include "sweep/plot_track.h"
#include "sweep/csv_table.h"
#include "sweep/sweep_file.h"

namespace medea {
namespace {

Result<std::size_t> Column(const CsvTable& table, const std::string& path, const std::string& option,
                           const std::string& name) {
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    if (table.header[i] == name) return i;
  }
  std::string names;
  for (const std::string& h : table.header) names += (names.empty() ? "" : ", ") + h;
  return Error{fmt::format("{}: {} {}: no such column; the table has {}", path, option, name, names)};
}

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

// Distinct values of a column, numerically sorted if they are all numbers, else as text.
std::vector<std::string> Levels(const CsvTable& table, std::size_t column) {
  std::vector<std::string> levels;
  for (const auto& row : table.rows) levels.push_back(row[column]);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  bool numeric = true;
  double ignored = 0;
  for (const std::string& l : levels) numeric = numeric && ParseNumber(l, &ignored);
  if (numeric) {
    std::sort(levels.begin(), levels.end(), [](const std::string& a, const std::string& b) {
      return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
    });
  }
  return levels;
}

std::string Quoted(const std::string& text) {  // a gnuplot single-quoted string
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string Num(double v) { return fmt::format("{}", v); }

using Figure = PlotFigure;

Result<Figure> OverGenerations(const CsvTable& t, const std::string& path, const PlotOptions& o) {
  const std::string x_name = o.x.empty() ? "generation" : o.x;
  Result<std::size_t> x = Column(t, path, "--x", x_name);
  if (!x) return Error{x.error()};
  Result<std::size_t> y = Column(t, path, "--y", o.y);
  if (!y) return Error{y.error()};
  std::optional<std::size_t> g;
  if (!o.group.empty()) {
    Result<std::size_t> gr = Column(t, path, "--group", o.group);
    if (!gr) return Error{gr.error()};
    g = *gr;
  }
  const std::vector<std::string> groups = g ? Levels(t, *g) : std::vector<std::string>{""};
  Figure f;
  std::vector<std::string> plots_band;
  std::vector<std::string> plots_line;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    std::map<double, std::vector<double>> by_x;
    for (const auto& row : t.rows) {
      if (g && row[*g] != groups[i]) continue;
      double xv = 0;
      double yv = 0;
      if (ParseNumber(row[*x], &xv) && ParseNumber(row[*y], &yv)) by_x[xv].push_back(yv);
    }
    f.data += fmt::format("# {}\n# {} median q1 q3 runs\n", g ? o.group + "=" + groups[i] : "all runs", x_name);
    for (auto& [xv, ys] : by_x) {
      const std::size_t n = ys.size();
      f.data += fmt::format("{} {} {} {} {}\n", Num(xv), Num(Quantile(ys, 0.5)), Num(Quantile(ys, 0.25)),
                            Num(Quantile(ys, 0.75)), n);
    }
    f.data += "\n\n";
    const std::string title = g ? o.group + " = " + groups[i] : "median";
    plots_band.push_back(fmt::format("data index {} using 1:3:4 with filledcurves lc {} fs transparent solid 0.2 noborder notitle",
                                     i, i + 1));
    plots_line.push_back(fmt::format("data index {} using 1:2 with lines lw 2 lc {} title {}", i, i + 1, Quoted(title)));
  }
  f.setup = fmt::format("set xlabel {}\nset ylabel {}\nset title {}\n", Quoted(x_name), Quoted(o.y),
                        Quoted(o.y + ": median across runs, band: quartiles"));
  std::string plot = "plot ";
  for (const std::string& p : plots_band) plot += p + ", \\\n     ";
  for (std::size_t i = 0; i < plots_line.size(); ++i) plot += plots_line[i] + (i + 1 < plots_line.size() ? ", \\\n     " : "\n");
  f.plot = plot;
  return f;
}

Result<Figure> SuccessVsPopulation(const CsvTable& t, const std::string& path, const PlotOptions& o) {
  const std::string x_name = o.x.empty() ? "robots.count" : o.x;
  const std::string g_name = o.group.empty() ? "medea.radio_radius" : o.group;
  Result<std::size_t> x = Column(t, path, "--x", x_name);
  if (!x) return Error{x.error()};
  Result<std::size_t> g = Column(t, path, "--group", g_name);
  if (!g) return Error{g.error()};
  Result<std::size_t> outcome = Column(t, path, "(summary table)", "outcome");
  if (!outcome) return Error{outcome.error() + " (give it summary.csv from medea collect)"};
  Figure f;
  std::string plot = "plot ";
  const std::vector<std::string> groups = Levels(t, *g);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    std::map<double, std::pair<int, int>> by_x;  // survived, runs
    for (const auto& row : t.rows) {
      double xv = 0;
      if (row[*g] != groups[i] || !ParseNumber(row[*x], &xv)) continue;
      by_x[xv].first += row[*outcome] == "survived" ? 1 : 0;
      by_x[xv].second += 1;
    }
    f.data += fmt::format("# {}={}\n# {} success_rate survived runs\n", g_name, groups[i], x_name);
    for (const auto& [xv, c] : by_x) {
      f.data += fmt::format("{} {} {} {}\n", Num(xv), Num(static_cast<double>(c.first) / c.second), c.first, c.second);
    }
    f.data += "\n\n";
    plot += fmt::format("data index {} using 1:2 with linespoints lw 2 pt 7 lc {} title {}{}", i, i + 1,
                        Quoted(g_name + " = " + groups[i]), i + 1 < groups.size() ? ", \\\n     " : "\n");
  }
  f.setup = fmt::format("set xlabel {}\nset ylabel 'success rate (fraction of runs that survived)'\n"
                        "set yrange [0:1.05]\nset title 'success rate'\n", Quoted(x_name));
  f.plot = plot;
  return f;
}

Result<Figure> Box(const CsvTable& t, const std::string& path, const PlotOptions& o) {
  if (o.x.empty()) return Error{"--kind box: expected --x PARAM (the parameter on the x axis)"};
  if (!o.group.empty()) return Error{"--kind box: --group is not supported (one box per --x value)"};
  Result<std::size_t> x = Column(t, path, "--x", o.x);
  if (!x) return Error{x.error()};
  Result<std::size_t> y = Column(t, path, "--y", o.y);
  if (!y) return Error{y.error()};
  Figure f;
  f.data = fmt::format("# position {} min q1 median q3 max runs\n", o.x);
  const std::vector<std::string> levels = Levels(t, *x);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    std::vector<double> ys;
    for (const auto& row : t.rows) {
      double yv = 0;
      if (row[*x] == levels[i] && ParseNumber(row[*y], &yv)) ys.push_back(yv);
    }
    if (ys.empty()) continue;
    const double lo = *std::min_element(ys.begin(), ys.end());
    const double hi = *std::max_element(ys.begin(), ys.end());
    const std::size_t n = ys.size();
    f.data += fmt::format("{} \"{}\" {} {} {} {} {} {}\n", i, levels[i],
                          Num(lo), Num(Quantile(ys, 0.25)), Num(Quantile(ys, 0.5)), Num(Quantile(ys, 0.75)), Num(hi), n);
  }
  f.setup = fmt::format("set xlabel {}\nset ylabel {}\nset title {}\nset boxwidth 0.5\n"
                        "set xrange [-0.75:{}]\nset style fill solid 0.3\n", Quoted(o.x), Quoted(o.y),
                        Quoted(o.y + " by " + o.x), Num(static_cast<double>(levels.size()) - 0.25));
  f.plot = "plot data using 1:4:3:7:6:xticlabels(2) with candlesticks whiskerbars lc 1 title 'quartiles, whiskers min-max', \\\n"
           "     data using 1:5:5:5:5 with candlesticks lc rgb 'black' lw 2 title 'median'\n";
  return f;
}

Result<Ok> WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) return Error{"cannot write " + path};
  return Ok{};
}

}  // namespace

int PlotCommand(const PlotOptions& o, std::ostream& out, std::ostream& err) {
  if (o.y.empty() && !IsTrackKind(o.kind)) {
    err << "medea plot: expected --y COLUMN (the indicator to plot)\n";
    return 2;
  }
  Result<CsvTable> table = ReadCsv(o.table_path);
  if (!table) {
    err << "medea plot: " << table.error() << "\n";
    return 2;
  }
  Result<Figure> figure = Error{""};
  if (o.kind == "over-generations") {
    figure = OverGenerations(*table, o.table_path, o);
  } else if (o.kind == "success-vs-population") {
    figure = SuccessVsPopulation(*table, o.table_path, o);
  } else if (o.kind == "box") {
    figure = Box(*table, o.table_path, o);
  } else if (o.kind == kFinalPositionsKind) {
    figure = FinalPositionsFigure(o.table_path, o);
  } else if (IsTrackKind(o.kind)) {
    figure = TrackFigure(*table, o.table_path, o);
  } else {
    err << "medea plot: --kind: expected over-generations, success-vs-population, box, "
           "final-positions, active, sun-distance or weights, got " << o.kind << "\n";
    return 2;
  }
  if (!figure) {
    err << "medea plot: " << figure.error() << "\n";
    return 2;
  }
  const std::filesystem::path base = std::filesystem::absolute(o.out_base);
  const std::filesystem::path dir = base.parent_path();
  const std::string name = base.filename().string();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string terminal_options = fmt::format("size {},{} noenhanced font 'sans,10'", o.width, o.height);
  std::string script = fmt::format(
      "# Written by medea plot ({} of {}); edit and run: gnuplot {}.gp (in this folder)\n"
      "data = {}\n"
      "set key outside right top box\nset grid\n{}"
      "set terminal pngcairo {}\nset output {}\n{}"
      "set terminal svg {}\nset output {}\nreplot\nset output\n",
      o.kind, o.table_path, name, Quoted(name + ".dat"), figure->setup, terminal_options,
      Quoted(name + ".png"), figure->plot, terminal_options, Quoted(name + ".svg"));
  for (const auto& [path, text] : {std::pair{base.string() + ".dat", figure->data},
                                   std::pair{base.string() + ".gp", script}}) {
    if (Result<Ok> w = WriteText(path, text); !w) {
      err << "medea plot: " << w.error() << "\n";
      return 1;
    }
  }
  if (!ProgramOnPath(o.gnuplot)) {
    err << "medea plot: " << o.gnuplot << " not found on PATH: install gnuplot (Debian: apt-get install "
           "gnuplot-nox), then run: cd " << dir.string() << " && gnuplot " << name << ".gp\n";
    return 1;
  }
  const ChildResult r = RunChild({o.gnuplot, name + ".gp"}, dir.string(), false);
  if (!r.started || r.exit_code != 0) {
    err << "medea plot: gnuplot " << base.string() << ".gp failed (exit " << r.exit_code << ")\n";
    return 1;
  }
  fmt::print(out, "wrote {0}.png and {0}.svg (data {0}.dat, script {0}.gp)\n", base.string());
  return 0;
}

}  // namespace medea
