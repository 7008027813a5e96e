// Motion of one robot for one step (SPEC 3): rotate first, then translate along the new heading;
// on collision retry with the speed reduced by 1 px at a time towards 0; if nothing is free the
// robot stays where it is (the rotation stands).
#pragma once

#include "engine/robot_table.h"
#include "engine/spatial_grid.h"
#include "engine/world.h"

namespace medea {

// True if a robot disc at p (robot `self` excluded) overlaps a wall, an obstacle or another robot.
// Touching is not overlapping.
bool DiscCollides(const World& world, const SpatialGrid& grid, Vec2 p, RobotId self);

// translation and rotation are the controller outputs in [-1, 1].
void MoveRobot(const World& world, RobotTable& robots, SpatialGrid& grid, RobotId self,
               double translation, double rotation);

}  // namespace medea
