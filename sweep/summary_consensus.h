// The `consensus` column of `medea collect`'s summary.csv: each run's consensus class at its end
// (replay/consensus_run.h, default thresholds), from a re-run of its log.
#pragma once

#include <string>

#include "common/result.h"

namespace medea {

inline constexpr char kSummaryConsensusColumn[] = "consensus";

// The class at the end of the run in `run_dir` ("toward", "away", "double", "misc",
// "extinction"), or "" when its scenario has no sun. Fails on a log that cannot be read or a
// re-run that diverges from it.
Result<std::string> FinalConsensusClass(const std::string& run_dir);

}  // namespace medea
