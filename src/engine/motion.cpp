#include "engine/motion.h"

#include "numeric/det_math.h"

namespace medea {

bool DiscCollides(const World& world, const SpatialGrid& grid, Vec2 p, RobotId self) {
  return world.DiscHitsStatic(p) || grid.AnyOtherWithin(p, 2 * world.robot_radius(), self);
}

void MoveRobot(const World& world, RobotTable& robots, SpatialGrid& grid, RobotId self,
               double translation, double rotation) {
  robots.SetHeading(self, dm::WrapAngle(robots.heading[self] + rotation * world.w_max_rad()));
  const Vec2 dir{robots.heading_cos[self], robots.heading_sin[self]};
  const double speed = translation * world.spec().v_max;
  const double sign = speed > 0 ? 1.0 : -1.0;
  const Vec2 from = robots.position[self];
  for (double v = speed; v * sign > 0; v -= sign) {
    const Vec2 to = from + v * dir;
    if (!DiscCollides(world, grid, to, self)) {
      robots.position[self] = to;
      grid.Move(self, to);
      return;
    }
  }
}

}  // namespace medea
