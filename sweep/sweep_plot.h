// `medea plot`: the standard figures of a sweep from a collected table (docs/sweeps.md), drawn
// by gnuplot. The data (BASE.dat) and the gnuplot script (BASE.gp) are written beside the
// figures so that users can edit and re-run them (`gnuplot BASE.gp` in BASE's folder); the
// script writes BASE.png (pngcairo) and BASE.svg.
//
// Kinds:
//   over-generations       --y over --x (default generation) from table.csv: median and
//                          quartile band across runs, one line per --group value;
//   success-vs-population  from summary.csv: the fraction of runs that survived against --x
//                          (default robots.count), one line per --group (default
//                          medea.radio_radius);
//   box                    from summary.csv: box plots of --y for each value of --x (box:
//                          quartiles, whiskers: min and max, bar: median);
//   final-positions        sweep/plot_final_positions.h;
//   active, sun-distance, weights  the tables of `medea track` (sweep/plot_track.h).
// Quartiles are R's type 7 (linear interpolation), as in the indicators.
#pragma once

#include <iosfwd>
#include <string>

namespace medea {

struct PlotOptions {
  std::string table_path;
  std::string kind;
  std::string y;
  std::string x;      // empty: the kind's default
  std::string group;  // empty: the kind's default (none for over-generations)
  std::string out_base;
  unsigned width = 800;
  unsigned height = 500;
  std::string gnuplot = "gnuplot";
};

// Returns 0 when the figures are written, 1 if gnuplot is missing or fails, 2 on bad input.
int PlotCommand(const PlotOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
