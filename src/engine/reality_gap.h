// The reality gap of the e-puck experiment in the engine (docs/model.md, "two_suns_real"):
// binary proximity, radio dropouts and stale sun information, each off unless its key of
// [reality_gap] is set (scenario/reality_gap_spec.h). What the run's future depends on lives in
// RealityGapState, part of the ModelState; the rest are pure functions.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "engine/storage_order.h"
#include "engine/event_queue.h"
#include "engine/neighbour_snapshot.h"
#include "engine/robot_table.h"
#include "engine/sensors.h"
#include "engine/world.h"
#include "scenario/reality_gap_spec.h"

namespace medea {

// Each column is empty while its effect is off, so that a run without the effect saves, restores
// and digests the very bytes it did before the effect existed.
struct RealityGapState {
  // Radio dropouts: the robot's steps still to spend out of the network, the one under way
  // included; 0: in the network.
  std::vector<std::uint32_t> offline_steps;
  // Stale sun, two values (bearing, distance) per robot: the reading its controller sees, and
  // the sample on its way to it, which arrives at the robot's step sun_sample_due (kNoSample:
  // none on its way).
  std::vector<double> sun_seen;
  std::vector<double> sun_sample;
  std::vector<std::uint64_t> sun_sample_due;
  static constexpr std::uint64_t kNoSample = ~std::uint64_t{0};

  void Configure(const RealityGapSpec& gap, std::uint32_t robot_count);
  // Moves the rows as RobotTable::Reorder does.
  void Reorder(const RowPermutation& rows);
  bool dropouts() const { return !offline_steps.empty(); }
  bool stale_sun() const { return !sun_seen.empty(); }
  // Out of the network now: it neither sends nor receives until its next step at least.
  bool Offline(RobotId r) const { return dropouts() && offline_steps[r] > 0; }
};

// --- Binary proximity. readings[0, kProximityRays) hold distance / range; each becomes 0 when
// below threshold / range (something closer than threshold px) and 1 otherwise, so that, as for
// continuous readings, a small value means near and 1 means nothing seen.
void BinaryProximity(double threshold, double range, double* readings);

// --- Radio dropouts.
// Robots whose bodies are less than this far apart touch: a move that would overlap backs off by
// whole px (engine/motion.h), so robots that bump stop up to 1 px apart.
inline constexpr double kContactGap = 1.0;
// The chance that a connected robot drops out at one of its steps: the rate per minute times the
// minutes a step lasts.
double DropoutChancePerStep(const ScenarioSpec& spec);
// True if another robot's body is less than kContactGap from self's.
// REQUIRES: snapshot holds the current positions.
bool TouchesAnotherRobot(const World& world, const NeighbourSnapshot& snapshot,
                         const RobotTable& robots, RobotId self);
// Robot r's radio at its step robots.steps[r] (before the step is counted): a dropout under way
// counts the step down; a connected robot drops out with DropoutChancePerStep (times the contact
// factor while it touches another robot), drawn statelessly from (seed, kRadioDropout, robot id,
// step).
// Returns whether r is out of the network for this step.
bool StepRadio(const World& world, std::uint64_t seed, const NeighbourSnapshot& snapshot,
               const RobotTable& robots, RobotId r, RealityGapState* gap);

// --- Stale sun.
// The step phase at which robot r samples the sun: it samples at its steps k with
// (k + phase) % sun_update_every == 0. Drawn statelessly from (seed, kSunSample, r).
std::uint32_t SunSamplePhase(std::uint64_t seed, RobotId r, std::uint32_t sun_update_every);

struct SunScratch {
  std::vector<RobotId> ids;
  std::vector<double> values;
  LandmarkScratch landmark;
};
// The sun readings of the robots at `rows`, stepping now, at their steps robots.steps[r]: first a
// sample due now arrives (it becomes the reading seen), then a robot due to sample measures the
// sun (SenseLandmark) and the sample arrives sun_delay steps later (at once if 0). At its first
// step a robot sees a fresh reading: every robot knows where the sun is when the run starts.
void UpdateSunReadings(const World& world, std::uint64_t seed, const RobotTable& robots,
                       std::span<const std::uint32_t> rows, Vec2 sun, RealityGapState* gap,
                       SunScratch* scratch);
// Copies the readings seen by ids[0, n) to out[i * stride] and out[i * stride + 1].
void CopySunReadings(const RealityGapState& gap, const RobotId* ids, std::size_t n, double* out,
                     std::size_t stride);

}  // namespace medea
