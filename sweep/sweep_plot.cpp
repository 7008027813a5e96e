#include "sweep/sweep_plot.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>

#include "sweep/child_process.h"
#include "sweep/csv_table.h"
#include "sweep/plot_final_positions.h"
#include "sweep/plot_kinds.h"
#include "sweep/plot_palette.h"
#include "sweep/plot_script.h"
#include "sweep/plot_selection.h"
#include "sweep/plot_track.h"

namespace medea {
namespace {

Result<Ok> WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) return Error{"cannot write " + path};
  return Ok{};
}

// The kind's default x and group, the group only when the table has that column.
PlotOptions WithDefaults(const PlotOptions& o, const CsvTable& table) {
  PlotOptions r = o;
  const auto has = [&](const std::string& name) {
    return std::find(table.header.begin(), table.header.end(), name) != table.header.end();
  };
  if (r.x.empty()) r.x = o.kind == "success-vs-population" ? "robots.count" : "generation";
  if (r.group.empty() && o.kind == "success-vs-population" && has("medea.radio_radius")) {
    r.group = "medea.radio_radius";
  }
  return r;
}

Result<PlotFigure> DrawKind(const PlotInput& input) {
  const std::string& kind = input.options.kind;
  if (kind == "over-generations") return OverGenerationsFigure(input);
  if (kind == "success-vs-population") return SuccessFigure(input);
  if (kind == "box") {
    if (input.options.x.empty() || input.options.x == "generation") {
      return Error{"--kind box: expected --x PARAM (the parameter on the x axis)"};
    }
    if (!input.options.group.empty()) {
      return Error{"--kind box: --group is not supported (one box per --x value; try --facet)"};
    }
    return BoxFigure(input);
  }
  return Error{fmt::format("--kind: expected over-generations, success-vs-population, box, "
                           "{}, active, sun-distance or weights, got {}", kFinalPositionsKind,
                           kind)};
}

Result<Ok> CheckPooled(const CsvTable& table, const PlotOptions& o) {
  const std::vector<std::string> axes = TableAxes(table);
  for (const std::string& p : o.pool) {
    if (std::find(axes.begin(), axes.end(), p) == axes.end()) {
      std::string names;
      for (const std::string& a : axes) names += (names.empty() ? "" : ", ") + a;
      return Error{fmt::format("--pool {}: not an axis of the sweep; its axes are {}", p,
                               names.empty() ? "none (not a collected table)" : names)};
    }
  }
  return CheckNothingPooled(table, axes, {o.x, o.group, o.facet}, o.pool, o.kind != "box");
}

// "12 runs" (distinct run ids), or "12 rows" for a table without run_id.
std::string RunCount(const CsvTable& table) {
  const auto id = std::find(table.header.begin(), table.header.end(), "run_id");
  if (id == table.header.end()) return fmt::format("{} rows", table.rows.size());
  std::set<std::string> runs;
  for (const auto& row : table.rows) runs.insert(row[id - table.header.begin()]);
  return fmt::format("{} run{}", runs.size(), runs.size() == 1 ? "" : "s");
}

struct Drawing {
  std::string title;  // above the panels
  std::vector<PlotPanel> panels;
};

// The panels of a table's figure: one, or one per value of --facet.
Result<Drawing> DrawTable(const PlotOptions& requested, const std::string& base_name) {
  Result<CsvTable> whole = ReadCsv(requested.table_path);
  if (!whole) return Error{whole.error()};
  const PlotOptions o = WithDefaults(requested, *whole);
  std::map<std::string, std::string> colours;
  if (Result<std::size_t> g = FindColumn(*whole, o.table_path, "--group", o.group); g) {
    colours = LevelColours(o.group, ColumnLevels(*whole, *g));
  }
  Result<std::vector<WhereFilter>> where = ParseWhereFilters(o.where);
  if (!where) return Error{where.error()};
  Result<CsvTable> table = FilterRows(*whole, o.table_path, *where);
  if (!table) return Error{table.error()};
  if (Result<Ok> pooled = CheckPooled(*table, o); !pooled) return Error{pooled.error()};
  std::vector<std::pair<std::string, CsvTable>> parts;
  if (o.facet.empty()) {
    parts.emplace_back("", *table);
  } else {
    Result<std::size_t> facet = FindColumn(*table, o.table_path, "--facet", o.facet);
    if (!facet) return Error{facet.error()};
    parts = SplitByColumn(*table, *facet);
  }
  Drawing drawing;
  const std::string note = SelectionNote(*where, o.pool);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Result<PlotFigure> figure = DrawKind({parts[k].second, o.table_path, o, colours});
    if (!figure) return Error{figure.error()};
    if (k == 0) drawing.title = figure->title + (note.empty() ? "" : "; " + note);
    if (!o.facet.empty()) {
      figure->title = fmt::format("{} = {} ({})", o.facet, parts[k].first, RunCount(parts[k].second));
    } else {
      figure->title = drawing.title;
    }
    const std::string file = o.facet.empty() ? base_name + ".dat" : fmt::format("{}.{}.dat", base_name, k + 1);
    if (!o.facet.empty()) figure->data = fmt::format("# {} = {}\n", o.facet, parts[k].first) + figure->data;
    drawing.panels.push_back({file, std::move(figure.value())});
  }
  return drawing;
}

// A figure of one run's `medea track` table: one panel, no sweep axes to choose from.
Result<Drawing> DrawTrack(const PlotOptions& o, const std::string& base_name) {
  if (!o.where.empty() || !o.facet.empty() || !o.pool.empty()) {
    return Error{fmt::format("--kind {}: --where, --facet and --pool choose runs of a sweep; a "
                             "track table is one run's", o.kind)};
  }
  Result<CsvTable> table = ReadCsv(o.table_path);
  if (!table) return Error{table.error()};
  Result<PlotFigure> figure = TrackFigure(*table, o.table_path, o);
  if (!figure) return Error{figure.error()};
  Drawing drawing{figure->title, {}};
  drawing.panels.push_back({base_name + ".dat", std::move(figure.value())});
  return drawing;
}

Result<Drawing> DrawFigure(const PlotOptions& o, const std::string& base_name) {
  if (IsTrackKind(o.kind)) return DrawTrack(o, base_name);
  if (o.kind != kFinalPositionsKind) return DrawTable(o, base_name);
  if (!o.facet.empty()) {
    return Error{fmt::format("--kind {}: --facet is not supported (its columns are --x within --group)",
                             kFinalPositionsKind)};
  }
  Result<PlotFigure> figure = FinalPositionsFigure(o.table_path, o);
  if (!figure) return Error{figure.error()};
  Result<std::vector<WhereFilter>> where = ParseWhereFilters(o.where);
  if (!where) return Error{where.error()};
  const std::string note = SelectionNote(*where, o.pool);
  if (!note.empty()) figure->title += "; " + note;
  Drawing drawing{figure->title, {}};
  drawing.panels.push_back({base_name + ".dat", std::move(figure.value())});
  return drawing;
}

// A gnuplot that fails may have created its figures, empty or cut short: they would look drawn.
void RemoveFigures(const std::string& base, const std::vector<std::string>& formats) {
  for (const std::string& format : formats) {
    std::error_code ignored;
    std::filesystem::remove(base + "." + format, ignored);
  }
}

}  // namespace

int PlotCommand(const PlotOptions& o, std::ostream& out, std::ostream& err) {
  if (o.y.empty() && !IsTrackKind(o.kind)) {
    err << "medea plot: expected --y COLUMN (the indicator to plot)\n";
    return 2;
  }
  if (Result<Ok> style = CheckPlotStyle(o.style); !style) {
    err << "medea plot: " << style.error() << "\n";
    return 2;
  }
  const PlotOutput output = ParsePlotOut(std::filesystem::absolute(o.out_base).string());
  const std::filesystem::path base(output.base);
  const std::filesystem::path dir = base.parent_path();
  const std::string name = base.filename().string();
  Result<Drawing> drawing = DrawFigure(o, name);
  if (!drawing) {
    err << "medea plot: " << drawing.error() << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string script = GnuplotScript(fmt::format("{} of {}", o.kind, o.table_path), drawing->title,
                                           drawing->panels, output, {o.style, o.width, o.height});
  std::vector<std::pair<std::string, std::string>> files;
  for (const PlotPanel& panel : drawing->panels) files.emplace_back((dir / panel.data_file).string(), panel.figure.data);
  files.emplace_back(base.string() + ".gp", script);
  for (const auto& [path, text] : files) {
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
    RemoveFigures(base.string(), output.formats);
    err << "medea plot: gnuplot " << base.string() << ".gp failed (exit " << r.exit_code
        << "): no figure was written\n";
    return 1;
  }
  std::string figures;
  for (std::size_t i = 0; i < output.formats.size(); ++i) {
    figures += fmt::format("{}{}.{}", i == 0 ? "" : i + 1 == output.formats.size() ? " and " : ", ",
                           base.string(), output.formats[i]);
  }
  fmt::print(out, "wrote {} (data {}, script {}.gp)\n", figures,
             drawing->panels.size() == 1 ? (dir / drawing->panels[0].data_file).string()
                                         : fmt::format("{}.1.dat to .{}.dat", base.string(), drawing->panels.size()),
             base.string());
  return 0;
}

}  // namespace medea
