// `medea track LOG`: what the real-robot study followed over a run, from a re-run of its log
// (replay/swarm_sampler.h), so the log need not carry poses:
//   - the active robots at every step, not only at generation ends;
//   - every robot's distance to the current sun, every k steps;
//   - per robot and generation, chosen weights of its genome, named as replay/weight_names.h
//     names them (e.g. "sun_bearing->rotation");
//   - the restarts.
//
// "Step s" is the control step at time s x kStep; its row is the state after it (the robots
// where it left them), before anything due at the next step, so the last step of a generation
// still shows that generation's robots, before its selections. The `generation` of a weights or
// restart row is the robot's own: the number of its generation ends before it, which is the
// run's generation in a synchronous run. Births and restarts at the run's end time (the
// selections of its last generation end) begin no generation of the run and have no row. A run
// that stops at extinction (run.stop_at_extinction) has no row for the steps it never took.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "replay/swarm_sampler.h"

namespace medea {

inline constexpr std::uint32_t kDefaultTrackEvery = 10;

struct TrackRequest {
  bool active = false;
  bool sun_distance = false;
  std::uint32_t every = kDefaultTrackEvery;  // steps between sun-distance samples, >= 1
  std::vector<std::string> weights;          // weight names; empty: no weights table
  bool restarts = false;
};

struct ActiveRow {
  std::uint64_t step = 0;
  std::uint32_t generation = 0;  // the run's generation of the step
  std::uint32_t active = 0;
};

struct SunDistanceRow {
  RobotId robot = 0;
  std::uint64_t step = 0;
  double distance = 0.0;  // px, from the robot's centre to the sun of that step
  bool active = false;
};

struct WeightRow {
  RobotId robot = 0;
  std::uint32_t generation = 0;
  GenomeId genome = kNoGenome;
  std::vector<double> values;  // one per requested weight, in request order
};

struct RestartRow {
  RobotId robot = 0;
  Time time = 0;
  std::uint32_t generation = 0;  // the robot's generation the restart begins
};

struct TrackReport {
  SamplerOutcome rerun;
  double seconds_per_step = 0.0;  // the scenario's clock.seconds_per_step; 0: none
  std::vector<std::string> weight_names;  // the requested names, in order
  std::vector<ActiveRow> active;
  std::vector<SunDistanceRow> sun_distance;  // in (step, robot) order
  std::vector<WeightRow> weights;            // in birth order
  std::vector<RestartRow> restarts;          // in time order
};

// Fails (a message naming the log) on a log that cannot be read or is corrupt, an unknown weight
// name (the message lists the valid ones), --sun-distance without a sun, or every = 0. A diverging
// re-run is a report with `rerun.divergence`, its rows up to the divergence.
Result<TrackReport> RunTrack(const std::string& log_path, const TrackRequest& request);

}  // namespace medea
