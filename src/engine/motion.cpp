#include "engine/motion.h"

#include "numeric/angle_arrays.h"
#include "numeric/det_math.h"

namespace medea {

bool DiscCollides(const World& world, const SpatialGrid& grid, Vec2 p, RobotId self) {
  return world.DiscHitsStatic(p) || grid.AnyOtherWithin(p, 2 * world.robot_radius(), self);
}

void MoveRobot(const World& world, RobotTable& robots, SpatialGrid& grid, RobotId self,
               double translation, double rotation) {
  robots.SetHeading(self, dm::WrapAngle(robots.heading[self] + rotation * world.w_max_rad()));
  if (TranslateRobot(world, robots, &grid, self, translation, nullptr)) {
    grid.Move(self, robots.position[self]);
  }
}

void TurnRobots(const World& world, RobotTable& robots, const RobotId* ids, std::size_t n,
                const double* rotations, std::size_t stride, TurnScratch* scratch) {
  scratch->heading.resize(n);
  scratch->sin.resize(n);
  scratch->cos.resize(n);
  double* heading = scratch->heading.data();
  for (std::size_t i = 0; i < n; ++i) {
    heading[i] = robots.heading[ids[i]] + rotations[i * stride] * world.w_max_rad();
  }
  dm::WrapAngleArray(heading, n);
  dm::SinCosArray(heading, scratch->sin.data(), scratch->cos.data(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const RobotId r = ids[i];
    robots.heading[r] = heading[i];
    robots.heading_sin[r] = scratch->sin[i];
    robots.heading_cos[r] = scratch->cos[i];
  }
}

namespace {

// DiscCollides against the robots of a nearby list instead of the grid: the same test on the
// same positions (the grid's are the robot table's), over a superset of the robots it finds.
bool DiscCollidesAmong(const World& world, const std::vector<Vec2>& positions,
                       const NearbyRobots& nearby, Vec2 p) {
  if (world.DiscHitsStatic(p)) return true;
  const double distance = 2 * world.robot_radius();
  const double limit = distance * distance;
  bool hit = false;  // no early exit: the list is short and its hits are unpredictable
  for (std::uint32_t i = 0; i < nearby.count; ++i) {
    hit |= LengthSquared(positions[nearby.ids[i]] - p) < limit;
  }
  return hit;
}

}  // namespace

bool TranslateRobot(const World& world, RobotTable& robots, const SpatialGrid* grid, RobotId self,
                    double translation, const NearbyRobots* nearby) {
  const Vec2 dir{robots.heading_cos[self], robots.heading_sin[self]};
  const double speed = translation * world.spec().v_max;
  const double sign = speed > 0 ? 1.0 : -1.0;
  const Vec2 from = robots.position[self];
  for (double v = speed; v * sign > 0; v -= sign) {
    const Vec2 to = from + v * dir;
    const bool collides = nearby != nullptr ? DiscCollidesAmong(world, robots.position, *nearby, to)
                                            : DiscCollides(world, *grid, to, self);
    if (!collides) {
      robots.position[self] = to;
      return true;
    }
  }
  return false;
}

}  // namespace medea
