// RealityGapSpec: the reality gap of the e-puck experiment (docs/model.md, "two_suns_real"), the
// ways the real robots differed from the simulated ones, each its own key of [reality_gap] and
// each off by default, so that every other scenario runs without them.
#pragma once

#include <cstdint>

namespace medea {

struct RealityGapSpec {
  // Binary proximity: a ray reads 0 (something there) when it hits a wall, an obstacle or a robot
  // closer than this many px from the body edge, else 1 (nothing seen). 0: off, readings stay
  // distance / range.
  double binary_proximity_below = 0.0;

  // Radio dropouts: a robot in the network leaves it (neither sends nor receives) with this
  // expected number of dropouts per minute of its connected time (needs clock.seconds_per_step),
  // drawn at each of its steps; 0: off.
  double dropout_per_minute = 0.0;
  // The rate is multiplied by this while the robot touches another robot (1: no difference).
  double dropout_contact_factor = 1.0;
  // A dropout lasts this many of the robot's steps.
  std::uint32_t dropout_steps = 1;

  // Stale sun information: a robot samples the sun's bearing and distance once every this many
  // of its steps (at a phase of its own) and sees a sample sun_delay steps after it was taken.
  // 0: off, the sun inputs are fresh at every step.
  std::uint32_t sun_update_every = 0;
  std::uint32_t sun_delay = 0;  // at most sun_update_every

  bool Enabled() const { return *this != RealityGapSpec{}; }
  bool operator==(const RealityGapSpec&) const = default;
};

}  // namespace medea
