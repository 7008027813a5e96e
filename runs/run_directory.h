// The directory one run writes (RunToDirectory, `medea run --out DIR`):
//
//   DIR/run.mlog         the event log (docs/log_format.md), unless the run writes none
//   DIR/scenario.toml    the run's scenario as canonical text (after every override)
//   DIR/indicators.csv   one row per generation (replay/indicators.h), flushed as they complete
//   DIR/outcome.csv      one row: survived or extinct, written last
//
// A run is complete when its run.mlog ends with its trailer and outcome.csv is there: the log
// is finished and indicators.csv closed before outcome.csv is written, so a run stopped or
// failed at any moment never looks complete.
#pragma once

#include <string>

namespace medea {

inline constexpr const char* kRunLogName = "run.mlog";
inline constexpr const char* kRunScenarioName = "scenario.toml";
inline constexpr const char* kRunIndicatorsName = "indicators.csv";
inline constexpr const char* kRunOutcomeName = "outcome.csv";

// The header line of outcome.csv.
inline constexpr const char* kOutcomeCsvHeader =
    "outcome,extinction_time,extinction_generation,robots_with_genome_at_end,end_time";

// True if the run in `run_dir` is complete (see above).
bool RunIsComplete(const std::string& run_dir);

}  // namespace medea
