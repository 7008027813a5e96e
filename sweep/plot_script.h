// The gnuplot script of `medea plot` (sweep/sweep_plot.h): one or more panels drawn once per
// output format, in the style asked for.
//
// Styles: screen (800 x 500 px figures, 10 pt sans) and paper (a single column of a two-column
// paper: 3.5 x 2.5 in, 8 pt sans, the PNG at 300 dpi, and no title above the figure, which a
// paper gives as its caption: the script keeps it as a comment). --width and --height are
// pixels (at 96 px per inch for the vector formats, 300 for a paper PNG).
#pragma once

#include <string>
#include <vector>

#include "common/result.h"
#include "sweep/plot_figure.h"

namespace medea {

struct PlotOutput {
  std::string base;                  // the path without the format's extension
  std::vector<std::string> formats;  // png, svg, pdf: the ones --out asked for
};

// BASE.png, BASE.svg or BASE.pdf: that format; anything else is a base for all three.
PlotOutput ParsePlotOut(const std::string& out);

struct PlotStyle {
  std::string name;  // screen or paper
  unsigned width = 0;   // pixels; 0: the style's
  unsigned height = 0;
};

Result<Ok> CheckPlotStyle(const std::string& name);

struct PlotPanel {
  std::string data_file;  // relative to the script's folder
  PlotFigure figure;
};

// The whole script. `title`: above the panels when there are several (each panel then keeps
// its own figure title); `about`: the first comment line (what was plotted from what).
std::string GnuplotScript(const std::string& about, const std::string& title,
                          const std::vector<PlotPanel>& panels, const PlotOutput& output,
                          const PlotStyle& style);

}  // namespace medea
