// `medea consensus LOG`: the consensus class (replay/consensus.h) of a logged run at chosen
// generation ends, from poses re-run from the log (replay/swarm_sampler.h).
//
// The default moments are the end of each sun period (the last generation before each sun move)
// and the end of the run. At a generation's end the robots stand where its last step left them;
// "active" means carrying the generation's genome.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "replay/consensus.h"
#include "replay/swarm_sampler.h"

namespace medea {

struct ConsensusOptions {
  std::string log_path;
  ConsensusThresholds thresholds;
  std::vector<std::uint32_t> generations;  // generation ends to classify; empty: the default
  bool no_sun_is_empty = false;  // a scenario without a sun: an empty report, not a failure
};

struct ConsensusRow {
  std::uint32_t generation = 0;  // the generation that ends at `time`
  Time time = 0;
  ConsensusMoment moment;
};

struct RobotPose {
  Vec2 position;
  bool active = false;
};

struct ConsensusReport {
  SamplerOutcome rerun;
  std::vector<ConsensusRow> rows;  // in time order; fewer than asked when the log is cut
  std::uint32_t generations_asked = 0;
  bool has_sun = true;  // false: the log was not re-run (no_sun_is_empty)
  std::vector<RobotPose> last_poses;  // every robot, active or not, at the last moment sampled
  double arena_width = 0.0;
  double arena_height = 0.0;
};

// Fails (a message naming the log) on a log that cannot be read, a scenario without a sun, a
// generation out of range or bad thresholds. A diverging re-run is a report with `divergence`.
Result<ConsensusReport> RunConsensus(const ConsensusOptions& options);

// The generation ends classified by default: each sun period's last generation, and the last.
std::vector<std::uint32_t> DefaultConsensusGenerations(std::uint32_t generations,
                                                       std::uint32_t sun_switch_every);

// The CSV: a header line, then one line per row (docs/consensus.md lists the columns).
std::string ConsensusCsv(const std::vector<ConsensusRow>& rows);
// One line: the class at the last moment, and the classes of every moment in order.
std::string ConsensusVerdict(const std::string& log_path, const ConsensusReport& report);

}  // namespace medea
