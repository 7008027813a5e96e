// `medea plot`: the standard figures of a sweep from a collected table (docs/sweeps.md), drawn
// by gnuplot. The data (BASE.dat, or one BASE.K.dat per panel with --facet) and the gnuplot
// script (BASE.gp) are written beside the figures so that users can edit and re-run them
// (`gnuplot BASE.gp` in BASE's folder); the script writes BASE.png (pngcairo), BASE.svg and
// BASE.pdf (pdfcairo, vector), or the one of them --out names.
//
// Kinds (sweep/plot_kinds.h):
//   over-generations       --y over --x (default generation) from table.csv: median and
//                          quartile band across runs, one line per --group value;
//   success-vs-population  from summary.csv: the fraction of runs that survived against --x
//                          (default robots.count) with its 95% Wilson interval, one line per
//                          --group (default medea.radio_radius when the table has it);
//   box                    from summary.csv: box plots of --y for each value of --x (box:
//                          quartiles, whiskers: min and max, bar: median, the runs as points
//                          when there are few);
//   final-positions        heat maps of the robots' final positions (plot_final_positions.h).
// Rows are chosen with --where and split into panels with --facet; an axis of the sweep that
// varies and is not shown is refused unless --pool names it (sweep/plot_selection.h).
//   active, sun-distance, weights  the tables of `medea track` (sweep/plot_track.h).
// Quartiles are R's type 7 (linear interpolation), as in the indicators.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace medea {

// The range of --width and --height, in pixels.
inline constexpr unsigned kPlotMinPixels = 100;
inline constexpr unsigned kPlotMaxPixels = 10000;

struct PlotOptions {
  std::string table_path;
  std::string kind;
  std::string y;
  std::string x;      // empty: the kind's default
  std::string group;  // empty: the kind's default (none for over-generations)
  std::vector<std::string> where;  // KEY=VALUE each
  std::string facet;               // empty: one panel
  std::vector<std::string> pool;   // axes pooled on purpose
  std::string style = "screen";    // screen or paper
  std::string out_base;            // BASE, or BASE.png, BASE.svg, BASE.pdf for that one format
  unsigned width = 0;              // 0: the style's (screen 800 x 500 px, paper 3.5 x 2.5 in)
  unsigned height = 0;
  std::string gnuplot = "gnuplot";
};

// Returns 0 when the figures are written, 1 if gnuplot is missing or fails (no figure is left,
// the data and the script are), 2 on bad input.
int PlotCommand(const PlotOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
