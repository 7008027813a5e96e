// The figures of `medea plot` drawn from one collected table (sweep/sweep_plot.h): each takes
// the rows chosen for one panel and returns its data and script (sweep/plot_figure.h). The
// x and group columns are the resolved ones (the kind's defaults filled in).
#pragma once

#include <map>
#include <string>

#include "common/result.h"
#include "sweep/csv_table.h"
#include "sweep/plot_figure.h"
#include "sweep/sweep_plot.h"

namespace medea {

// Runs with at most this many values per box are drawn as points over the box.
inline constexpr std::size_t kBoxPointsUpTo = 30;

struct PlotInput {
  const CsvTable& table;
  const std::string& path;      // the table's file, for errors
  const PlotOptions& options;   // x and group resolved
  const std::map<std::string, std::string>& colours;  // of the group's values (plot_palette.h)
};

Result<PlotFigure> OverGenerationsFigure(const PlotInput& input);
Result<PlotFigure> SuccessFigure(const PlotInput& input);
Result<PlotFigure> BoxFigure(const PlotInput& input);

// A gnuplot single-quoted string.
std::string GnuplotQuoted(const std::string& text);

}  // namespace medea
