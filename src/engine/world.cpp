#include "engine/world.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "geometry/ray_cast.h"
#include "numeric/det_math.h"

namespace medea {
namespace {

Error Invalid(const std::string& what) { return Error{"invalid scenario: " + what}; }

// Times are int64 time units (1000 per step): the run's length, and the sun's period, in steps
// must stay far enough below 2^63 / 1000 that adding a delay to a time cannot overflow.
constexpr double kMaxRunSteps = 1e15;

Result<Ok> CheckRunLength(const ScenarioSpec& spec) {
  const double lifetime = spec.lifetime;
  if (lifetime * spec.generations > kMaxRunSteps) {
    return Invalid(fmt::format("medea.lifetime x run.generations = {} x {} steps: at most {:.0e}",
                               spec.lifetime, spec.generations, kMaxRunSteps));
  }
  if (lifetime * spec.sun_switch_every_generations > kMaxRunSteps) {
    return Invalid(fmt::format("medea.lifetime x sun.switch_every_generations = {} x {} steps: at "
                               "most {:.0e}", spec.lifetime, spec.sun_switch_every_generations,
                               kMaxRunSteps));
  }
  return Ok{};
}

}  // namespace

double MinGridCell(double width, double height) { return std::sqrt(width * height / 4e6); }

Result<World> World::Compile(const ScenarioSpec& spec) {
  World world;
  world.spec_ = spec;
  const double r = spec.robot_radius;
  if (!(spec.width > 2 * r) || !(spec.height > 2 * r)) {
    return Invalid("the arena is smaller than one robot");
  }
  // Half the free area is a generous bound for rejection placement to terminate quickly.
  const double disc_area = dm::kPi * r * r;
  if (spec.robot_count * disc_area > 0.5 * spec.width * spec.height) {
    return Invalid(fmt::format("robots.count = {} robots of robots.radius = {} cover more than half "
                               "the {} x {} arena: lower robots.count or robots.radius",
                               spec.robot_count, spec.robot_radius, spec.width, spec.height));
  }
  if (Result<Ok> length = CheckRunLength(spec); !length) return Error{length.error()};
  for (const Vec2& sun : spec.sun_positions) {
    if (sun.x < 0 || sun.x > spec.width || sun.y < 0 || sun.y > spec.height) {
      return Invalid("a sun position lies outside the arena");
    }
  }
  world.diagonal_ = std::sqrt(spec.width * spec.width + spec.height * spec.height);
  world.w_max_rad_ = spec.w_max_deg * (dm::kPi / 180.0);

  world.controller_.hidden = spec.hidden;
  // Translation and rotation; the altruism scenarios add the harvest fraction (kept in the
  // fixed-cost variant too, unused, so that every altruism genome has the same 78 weights).
  world.controller_.outputs = spec.harvest == HarvestMode::kWhole ? 2 : 3;
  for (InputGroup group : spec.inputs) world.controller_.inputs += InputGroupWidth(group);
  if (world.controller_.inputs == 0) return Invalid("controller.inputs is empty");

  for (const ObstacleSegment& seg : spec.obstacles) {
    world.obstacles_.push_back(Capsule{seg.a, seg.b, 0.5 * seg.thickness});
  }

  const std::uint32_t checkpoint_steps =
      spec.checkpoint_every == 0 ? spec.lifetime : spec.checkpoint_every;
  world.checkpoint_period_ = StepsToTime(checkpoint_steps);
  if (spec.robot_count >= kMaxRobotCount) {  // for SigmaCoinKey (world.h)
    return Invalid(fmt::format("robots.count must be below {}", kMaxRobotCount));
  }
  world.sun_period_ =
      (spec.sun_positions.size() > 1 && spec.sun_switch_every_generations > 0)
          ? StepsToTime(std::int64_t{spec.lifetime} * spec.sun_switch_every_generations)
          : 0;

  // Static obstacle grids: sensing looks up to sensor range from the body's edge; contacts
  // only need the capsules a disc in the cell can touch, so their grid is finer and its lists
  // much shorter.
  const double min_cell = MinGridCell(spec.width, spec.height);
  world.sensor_grid_.Build(world.obstacles_, spec.width, spec.height,
                           std::max({16.0, spec.sensor_range + r + 1.0, min_cell}),
                           spec.sensor_range + r);
  world.contact_grid_.Build(world.obstacles_, spec.width, spec.height, std::max(16.0, min_cell), r);
  return world;
}

bool World::DiscHitsObstacle(Vec2 p) const {
  const double r = spec_.robot_radius;
  for (std::uint32_t i : contact_grid_.Near(p)) {
    const Capsule& c = obstacles_[i];
    const double limit = c.half_width + r;
    if (PointSegmentDistanceSquared(p, c.a, c.b) < limit * limit) return true;
  }
  return false;
}

}  // namespace medea
