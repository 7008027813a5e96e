// Motion of one robot for one step (docs/model.md, "Motion"): rotate first, then translate along
// the new heading; on collision retry with the speed reduced by 1 px at a time towards 0; if
// nothing is free the robot stays where it is (the rotation stands).
#pragma once

#include <cstddef>
#include <vector>

#include "engine/robot_table.h"
#include "engine/sensors.h"
#include "engine/spatial_grid.h"
#include "engine/world.h"

namespace medea {

// True if a robot disc at p (robot `self` excluded) overlaps a wall, an obstacle or another robot.
// Touching is not overlapping.
bool DiscCollides(const World& world, const SpatialGrid& grid, Vec2 p, RobotId self);

// translation and rotation are the controller outputs in [-1, 1].
void MoveRobot(const World& world, RobotTable& robots, SpatialGrid& grid, RobotId self,
               double translation, double rotation);

// MoveRobot in two parts, for a step of many robots. The turn depends on no other robot, so
// TurnRobots turns robots ids[0, n) at once (rotations[i * stride] is robot ids[i]'s output),
// with the new headings' WrapAngle and SinCos as array code without branches
// (numeric/angle_arrays.h); TranslateRobot then moves each along its new heading, in the order
// of moves. Together they give MoveRobot's bits.
struct TurnScratch {
  std::vector<double> heading, sin, cos;
};
void TurnRobots(const World& world, RobotTable& robots, const RobotId* ids, std::size_t n,
                const double* rotations, std::size_t stride, TurnScratch* scratch);
// With `nearby`, the contact tests look only at its robots (a superset of every robot this move
// can touch: see Simulation's nearby lists), otherwise they ask `grid`, which must hold every
// robot's current position; the answer is the same. Moves self in the robot table only, and
// returns whether it moved: updating the grid is the caller's.
bool TranslateRobot(const World& world, RobotTable& robots, const SpatialGrid* grid, RobotId self,
                    double translation, const NearbyRobots* nearby);

}  // namespace medea
