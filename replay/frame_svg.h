// `medea frame`: the arena at one step of a logged run as SVG, in the replay page's colours:
// a still for a paper. The run is re-run (and checked against the log) up to that step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.h"
#include "replay/divergence.h"

namespace medea {

// kRegion: the consensus region of each active robot at `medea consensus`'s default thresholds
// (replay/consensus.h); kCluster: its genome's cluster in its generation, as the page's cluster
// colours (replay/genome_clusters.h).
enum class FrameColour { kState, kLineage, kSigma, kEnergy, kRegion, kCluster };

// "state", "lineage", "sigma", "energy", "region", "cluster"; nullopt for anything else.
std::optional<FrameColour> ParseFrameColour(std::string_view name);

struct FrameOptions {
  std::string log_path;
  std::int64_t at_step = 0;  // the state before that step's events; the run's last step: after
  FrameColour colour = FrameColour::kState;
};

struct FrameResult {
  std::string svg;  // empty when the re-run diverged
  std::uint32_t robots = 0;
  std::optional<Divergence> divergence;
};

// Errors: the log cannot be read or is corrupt before the step, the step is past the run's end
// or past a truncated log's end, energy colours for a scenario without energy, region colours
// without a sun, cluster colours for a run with fewer than 2 living genomes.
Result<FrameResult> MakeFrameSvg(const FrameOptions& options);

}  // namespace medea
