#include "sweep/plot_script.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "sweep/plot_kinds.h"

namespace medea {
namespace {

constexpr double kVectorDpi = 96;   // gnuplot's svg pixels; pdfcairo takes inches
constexpr double kPaperDpi = 300;

struct Terminal {
  double width_px = 0;
  double height_px = 0;
  double dpi = kVectorDpi;  // of a PNG
  int font_pt = 10;
};

Terminal TerminalOf(const PlotStyle& style) {
  Terminal t;
  if (style.name == "paper") {
    t = {3.5 * kPaperDpi, 2.5 * kPaperDpi, kPaperDpi, 8};
  } else {
    t = {800, 500, kVectorDpi, 10};
  }
  if (style.width > 0) t.width_px = style.width;
  if (style.height > 0) t.height_px = style.height;
  return t;
}

// pngcairo draws fonts and lines as for a screen (96 dpi); a paper PNG scales them to its own.
std::string TerminalLine(const std::string& format, const Terminal& t) {
  const std::string font = fmt::format("noenhanced font 'sans,{}'", t.font_pt);
  if (format == "png") {
    const double scale = t.dpi == kPaperDpi ? kPaperDpi / kVectorDpi : 1.0;
    return fmt::format("set terminal pngcairo size {},{} {} fontscale {:.3g} linewidth {:.3g}",
                       std::lround(t.width_px), std::lround(t.height_px), font, scale, scale);
  }
  const double inches_w = t.width_px / t.dpi;
  const double inches_h = t.height_px / t.dpi;
  if (format == "svg") {
    return fmt::format("set terminal svg size {},{} {}", std::lround(inches_w * kVectorDpi),
                       std::lround(inches_h * kVectorDpi), font);
  }
  return fmt::format("set terminal pdfcairo size {:.3g}in,{:.3g}in {}", inches_w, inches_h, font);
}

std::string Indented(const std::string& lines) {
  std::string out;
  std::size_t start = 0;
  while (start < lines.size()) {
    const std::size_t end = lines.find('\n', start);
    const std::string line = lines.substr(start, end == std::string::npos ? std::string::npos : end - start);
    out += (line.empty() ? "" : "  ") + line + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// A paper's figure has a caption instead of a title: the script keeps it as a comment.
// An empty title leaves the one the figure's setup may set.
std::string TitleLine(const std::string& title, bool paper) {
  if (title.empty()) return "";
  const std::string line = fmt::format("set title {}\n", GnuplotQuoted(title));
  return paper ? "unset title\n# " + line : line;
}

std::string PanelText(const PlotPanel& panel, bool paper) {
  std::string text = fmt::format("data = {}\n", GnuplotQuoted(panel.data_file));
  return text + panel.figure.setup + TitleLine(panel.figure.title, paper) + panel.figure.plot;
}

}  // namespace

PlotOutput ParsePlotOut(const std::string& out) {
  const std::filesystem::path path(out);
  const std::string ext = path.extension().string();
  for (const char* format : {"png", "svg", "pdf"}) {
    if (ext == std::string(".") + format) {
      return {std::filesystem::path(path).replace_extension().string(), {format}};
    }
  }
  return {out, {"png", "svg", "pdf"}};
}

Result<Ok> CheckPlotStyle(const std::string& name) {
  if (name == "screen" || name == "paper") return Ok{};
  return Error{"--style: expected screen or paper, got " + name};
}

std::string GnuplotScript(const std::string& about, const std::string& title,
                          const std::vector<PlotPanel>& panels, const PlotOutput& output,
                          const PlotStyle& style) {
  const Terminal terminal = TerminalOf(style);
  const std::string name = std::filesystem::path(output.base).filename().string();
  const bool paper = style.name == "paper";
  // A column is narrow: one legend entry per line.
  std::string body = paper ? "set key below vertical maxcols 1\nset grid\n" : "set key below\nset grid\n";
  if (panels.size() == 1) {
    body += PanelText(panels[0], paper);
  } else {
    const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(panels.size()))));
    const std::size_t rows = (panels.size() + columns - 1) / columns;
    body += fmt::format("{}set multiplot layout {},{}{}\n", paper ? "# title: " + title + "\n" : "", rows,
                        columns, paper ? "" : " title " + GnuplotQuoted(title));
    // A value has one colour in every panel, so the first panel's legend serves them all, inside
    // it: below each panel, the legends would squeeze the plots.
    for (std::size_t k = 0; k < panels.size(); ++k) {
      body += k == 0 ? "set key inside top right opaque box\n" : "unset key\n";
      body += PanelText(panels[k], false);  // the facets' names
    }
    body += "unset multiplot\n";
  }
  std::string formats;
  for (const std::string& f : output.formats) formats += (formats.empty() ? "" : " ") + f;
  std::string script = fmt::format("# Written by medea plot ({}); edit and run: gnuplot {}.gp (in this folder)\n", about, name);
  script += fmt::format("do for [format in \"{}\"] {{\n", formats);
  for (const std::string& f : output.formats) {
    script += fmt::format("  if (format eq '{}') {{\n    {}\n  }}\n", f, TerminalLine(f, terminal));
  }
  script += fmt::format("  set output {}.'.'.format\n", GnuplotQuoted(name));
  script += Indented(body);
  return script + "  set output\n}\n";
}

}  // namespace medea
