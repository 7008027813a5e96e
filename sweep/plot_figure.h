// One figure of `medea plot` (sweep/sweep_plot.h) before it is drawn: the data gnuplot reads and
// the script lines that draw it.
#pragma once

#include <string>

namespace medea {

struct PlotFigure {
  std::string data;   // BASE.dat
  std::string setup;  // labels, ranges
  std::string plot;   // the plot command (drawn twice: PNG, then SVG by replot)
};

}  // namespace medea
