// `medea plot OUT/points.csv --kind final-positions --y orientation|distance`: heat maps of where
// every robot stood at the end of the runs of a sweep (docs/sweeps.md), from the
// final_positions.csv that `medea collect` writes beside each run's log
// (sweep/summary_consensus.h).
//
// One column per value of --x (default robots.count), grouped by --group (default
// medea.radio_radius); down each column, the robots of all that setting's runs in 20 bins of
// the normalised orientation or distance (0..100), coloured by the share of the column's robots
// in each bin.
#pragma once

#include <string>

#include "common/result.h"
#include "sweep/plot_figure.h"
#include "sweep/sweep_plot.h"

namespace medea {

inline constexpr char kFinalPositionsKind[] = "final-positions";
inline constexpr int kFinalPositionBins = 20;

// Fails when points_path is not a sweep's points.csv, a column is unknown, --y is not
// orientation or distance, or no run has a final_positions.csv (collect not run).
Result<PlotFigure> FinalPositionsFigure(const std::string& points_path, const PlotOptions& options);

}  // namespace medea
