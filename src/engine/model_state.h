// ModelState: the complete state of a run, the boundary a snapshot writes. With the World
// (compiled from the scenario) and the RunOptions, it determines the rest of the run: a
// simulation restored from it takes the same decisions and writes the same events. What the
// engine derives from it to go faster lives in SpeedCaches (engine/speed_caches.h), and its
// per-step scratch in Simulation; neither is state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "common/time.h"
#include "engine/coverage_map.h"
#include "engine/event_queue.h"
#include "engine/food_field.h"
#include "engine/one_plus_one_table.h"
#include "engine/reality_gap.h"
#include "engine/robot_table.h"
#include "numeric/random_stream.h"

namespace medea {

struct ModelState {
  Time now = 0;
  bool done = false;
  EventQueue queue;                  // every event scheduled and not yet handled
  std::uint32_t global_sequence = 0;  // sequence counter of global events
  // Some columns of the table are not state: heading_cos and heading_sin follow heading
  // (RobotTable::SetHeading), outputs hold the step under way only, and the slots only say
  // where in the genome store a robot's weights and the lists' are.
  RobotTable robots;
  OnePlusOneTable one_plus_one;  // the (1+1) algorithms only: empty in a mEDEA run
  FoodField food;
  std::vector<Time> regrow_at;  // per item: when it comes back (meaningful while away)
  CoverageMap coverage;         // the cells each robot visited in its lifetime
  RandomStream step_order_rng;  // shuffles the order robots move in, step after step
  GenomeId next_genome_id = 0;
  std::uint32_t active_count = 0;
  std::size_t sun_index = 0;
  bool energy_phase = false;   // food and energy count (after any free run)
  std::uint32_t lag_max = 0;   // EP_LagMax in steps, raised by increasing pressure
  Time extinction_time = -1;   // no robot active and none can become active again; -1: alive
  RealityGapState gap;         // the e-puck experiment's dropouts and stale sun (empty when off)
};

// Digest of the full state, as logged at every checkpoint (engine/state_digest.h). It reads
// every robot's silent steps only when the maturity rule is on (energy.maturity_steps > 0), so
// that the digests of runs without the rule did not change when it came.
std::uint64_t DigestOf(const ModelState& state, bool maturity_rule);

}  // namespace medea
