// One figure (or one panel) of `medea plot` (sweep/sweep_plot.h) before it is drawn: the data
// gnuplot reads and the script lines that draw it. The script refers to its data file as the
// gnuplot variable `data`.
#pragma once

#include <string>

namespace medea {

struct PlotFigure {
  std::string data;   // the data file's text
  std::string title;  // what the figure shows, without quotes; empty: whatever setup sets
  std::string setup;  // labels, ranges
  std::string plot;   // the plot command, drawn once per output format
};

}  // namespace medea
