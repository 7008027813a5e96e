// What `medea collect` takes from a re-run of each run's log: the `consensus` column of
// summary.csv (the class at the end of the run, replay/consensus_run.h, default thresholds) and,
// beside the log, final_positions.csv (every robot at the run's end, for `medea plot --kind
// final-positions`).
#pragma once

#include <string>

#include "common/result.h"
#include "replay/consensus_run.h"

namespace medea {

inline constexpr char kSummaryConsensusColumn[] = "consensus";
inline constexpr char kFinalPositionsName[] = "final_positions.csv";
inline constexpr char kFinalPositionsHeader[] = "robot,active,x,y,orientation,distance";

// final_positions.csv's text: one row per robot. `orientation` is the angle of the robot's
// position around the arena's centre, from the +y axis toward +x, and `distance` its distance
// from the centre over half the diagonal, both scaled to 0..100 (two_suns: the east sun at
// orientation 25, the west one at 75).
std::string FinalPositionsCsv(const std::vector<RobotPose>& poses, double width, double height);

// The class at the end of the run in `run_dir` ("toward", "away", "double", "misc",
// "extinction"), or "" when its scenario has no sun; writes the run's final_positions.csv (for a
// scenario with a sun). Fails on a log that cannot be read, a re-run that diverges from it, or a
// file that cannot be written.
Result<std::string> SummariseFinalSwarm(const std::string& run_dir);

}  // namespace medea
