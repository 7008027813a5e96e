// Sensing: the eight proximity rays and the landmark inputs (SPEC 3, 4).
#pragma once

#include <vector>

#include "engine/robot_table.h"
#include "engine/neighbour_snapshot.h"
#include "engine/world.h"

namespace medea {

// Fills out[0..8) with distance / range in [0, 1] along rays at 0, 45, ..., 315 degrees from
// the heading, cast from the body edge; 1 means nothing within range. Rays see walls, obstacles
// and other robots.
//
// When `within` is given, the same pass also appends to it the robots whose centre lies within
// radio_radius of self's (self excluded), in snapshot order: the receivers of its broadcast.
// REQUIRES: snapshot holds the current positions; within == nullptr or
// radio_radius <= sensor_range + 2 * robot radius.
void SenseProximity(const World& world, const RobotTable& robots,
                    const NeighbourSnapshot& snapshot, RobotId self, double* out,
                    double radio_radius = 0.0, std::vector<RobotId>* within = nullptr);

// The robot pass of SenseProximity runs 4 single-precision lanes at a time, or 8 on x86-64 CPUs
// with AVX2 (chosen at run time). The lane counts this machine can run, the default first; and
// SenseProximity with a chosen one. Every choice gives the same readings (tests compare them).
std::vector<int> SensingLaneChoices();
void SenseProximityWithLanes(int lanes, const World& world, const RobotTable& robots,
                             const NeighbourSnapshot& snapshot, RobotId self, double* out,
                             double radio_radius = 0.0, std::vector<RobotId>* within = nullptr);

// Bearing of target relative to the heading / pi in [-1, 1], and distance / diagonal in [0, 1].
void SenseLandmark(const World& world, Vec2 position, double heading, Vec2 target, double* out);

}  // namespace medea
