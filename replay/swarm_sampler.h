// Re-runs a log (replay/rerun.h) and hands the simulation to a callback at chosen moments, for
// analyses that need the robots' poses or genomes, which the log need not carry: consensus
// classes (replay/consensus_run.h), genome space (replay/genome_space_run.h) and tracks
// (replay/track.h).
//
// The re-run is checked against the log as `medea verify` does, and stops at the first
// divergence or where a cut log ends, so every sample describes the logged run.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "engine/simulation.h"
#include "events/event_sink.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "replay/divergence.h"

namespace medea {

// Called at each moment, with the state after every event before that time: at a generation's
// end time, the robots stand where the generation's last step left them, before its selections.
using SampleCallback = std::function<void(Time time, const Simulation& sim)>;

struct SamplerOutcome {
  LogHeader header;
  std::optional<Divergence> divergence;
  std::uint64_t events_matched = 0;
  LogStatus log_status;
  std::size_t moments_sampled = 0;  // fewer than asked when the log is cut short
};

// Opens the log, calls `setup` with the compiled world and the log's header (to choose the
// moments; it may fail), re-runs it, calls `sample` at each of the moments `setup` returned
// (sorted, each at most the run's end; in a branch's log, only those after its branch point) and
// checks the rest of the log. `observer` (may be null) sees every event of the re-run that
// matched the log, as it is matched. Fails when the log cannot be opened or is corrupt.
using MomentChooser =
    std::function<Result<std::vector<Time>>(const World& world, const LogHeader& header)>;
Result<SamplerOutcome> RerunAndSample(const std::string& log_path, const MomentChooser& setup,
                                      const SampleCallback& sample,
                                      EventSink* observer = nullptr);

}  // namespace medea
