// `medea plot` kinds that draw the tables of `medea track` (replay/track_csv.h, docs/track.md):
//
//   active        active robots per step, a line (from `track --active`);
//   sun-distance  a density map of the active robots' distance to the sun over time: time on x,
//                 distance on y (40 bins), colour = robots in the bin at a sample, averaged over
//                 the samples of a time bin (at most 200 time bins; one sample each when the
//                 table has no more samples than that), on a log scale: a swarm gathered at the
//                 sun would otherwise hide the few robots elsewhere (from `track --sun-distance`);
//   weights       every weight column over generations: one point per robot and generation, and
//                 the median across robots as a line (from `track --weights ...`).
// Time is in minutes when the table has a `seconds` column, else in steps. None takes --y, --x
// or --group.
#pragma once

#include <string>

#include "common/result.h"
#include "sweep/csv_table.h"
#include "sweep/plot_figure.h"
#include "sweep/sweep_plot.h"

namespace medea {

inline constexpr int kSunDistanceBins = 40;
inline constexpr std::size_t kMaxTimeBins = 200;

bool IsTrackKind(const std::string& kind);

// Fails when the table lacks a column its kind needs, or has no row to draw.
Result<PlotFigure> TrackFigure(const CsvTable& table, const std::string& path,
                               const PlotOptions& options);

}  // namespace medea
