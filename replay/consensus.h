// Behavioural consensus: where the active robots of a swarm stand relative to the sun, as one
// of five classes (docs/consensus.md).
//
//   toward      more than `majority` of the active robots are in the region near the sun;
//   away        more than `majority` are in the region far from it (the opposite end);
//   double      two or more groups, each holding at least `group_share` of the active robots,
//               together more than `majority`, at the moment and `stable` lifetimes before it;
//   misc        anything else (robots spread out, along the walls, ignoring the sun);
//   extinction  no active robot.
//
// The regions are distances to the sun as fractions of the farthest an arena point can be from
// it (the sun's distance to the farthest corner), so the thresholds mean the same in any arena.
// Groups are the connected components of the robots within `group_link` of that same reach of
// each other (single linkage). The classes are tested in the order above, toward first.
//
// Pure functions of positions: the same poses give the same class, bit for bit, on any build
// (sums in index order, no library reductions).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "geometry/vec2.h"

namespace medea {

enum class ConsensusClass : std::uint8_t { kToward, kAway, kDouble, kMisc, kExtinction };
inline constexpr int kConsensusClassCount = 5;
std::string_view ConsensusClassName(ConsensusClass c);

// Every threshold is a fraction, so none depends on the scenario's size or population.
struct ConsensusThresholds {
  double near = 0.25;         // toward region: distance to the sun <= near x reach
  double far = 0.75;          // away region: distance to the sun >= far x reach
  double majority = 0.5;      // toward or away: a region holds more than this share
  double group_link = 0.05;   // robots within group_link x reach of each other are one group
  double group_share = 0.2;   // a group counts for double when it holds at least this share
  double stable = 0.25;       // lifetimes before the moment at which double must hold too
};

// Sets one threshold from "key=value" (key one of the field names above). Fails with a message
// naming the key and what was expected; the thresholds are unchanged then.
Result<Ok> SetConsensusThreshold(std::string_view assignment, ConsensusThresholds* thresholds);
// Checks the thresholds together (near < far, every value in its range).
Result<Ok> CheckConsensusThresholds(const ConsensusThresholds& thresholds);
// "near=0.25,far=0.75,...": the thresholds as they were applied, for headers and docs.
std::string ConsensusThresholdsText(const ConsensusThresholds& thresholds);

// The active robots of a swarm at one moment, in an arena of width x height with the sun at
// `sun`.
struct SwarmPoses {
  double width = 0.0;
  double height = 0.0;
  Vec2 sun;
  std::vector<Vec2> active;
};

struct ConsensusMoment {
  ConsensusClass cls = ConsensusClass::kExtinction;
  std::uint32_t active = 0;
  double share_toward = 0.0;  // shares of the active robots in each region (they sum to 1)
  double share_middle = 0.0;
  double share_away = 0.0;
  std::uint32_t groups = 0;         // groups holding at least group_share
  double largest_group_share = 0.0;
  double distance_q1 = 0.0;         // distance to the sun in px: quartiles and median
  double distance_median = 0.0;
  double distance_q3 = 0.0;
};

// The farthest any point of the arena is from the sun.
double SunReach(const SwarmPoses& poses);

// The region of a robot at `distance` from the sun, `reach` being SunReach.
enum class SunRegion : std::uint8_t { kToward, kMiddle, kAway };
SunRegion RegionAt(double distance, double reach, const ConsensusThresholds& thresholds);

// Sizes of the single-linkage groups of `points` with link distance `link`, largest first.
std::vector<std::uint32_t> GroupSizes(const std::vector<Vec2>& points, double link);

// Classifies `now`; `earlier` is the same swarm `stable` lifetimes before (pass `now` again when
// there is no earlier moment), consulted only for double.
ConsensusMoment ClassifySwarm(const SwarmPoses& now, const SwarmPoses& earlier,
                              const ConsensusThresholds& thresholds);

}  // namespace medea
