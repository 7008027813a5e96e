// World: the immutable, compiled form of a ScenarioSpec (spec -> world -> running state: see
// scenario/scenario_spec.h).
//
// Compiling checks the invariants the engine relies on (the arena can hold the robots, the sun
// lies inside the arena, the controller has inputs) and precomputes what the hot path needs:
// angles in radians, the controller's shape, capsules for obstacles and a static grid of them.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "common/time.h"
#include "engine/capsule_grid.h"
#include "engine/controller.h"
#include "geometry/vec2.h"
#include "scenario/scenario_spec.h"

namespace medea {

inline constexpr int kProximityRays = 8;

// The sigma coin of a reception is drawn from one word that packs its time and receiver, the
// receiver in the low kReceiverKeyBits bits. The packing is one-to-one only for receivers below
// kMaxRobotCount, which World::Compile enforces on robots.count.
inline constexpr int kReceiverKeyBits = 20;
inline constexpr std::uint32_t kMaxRobotCount = std::uint32_t{1} << kReceiverKeyBits;
inline constexpr std::uint64_t SigmaCoinKey(Time time, RobotId receiver) {
  return (static_cast<std::uint64_t>(time) << kReceiverKeyBits) | receiver;
}

// The smallest cell size that keeps a grid over the arena under about four million cells.
// Grid cell sizes only change how much work a query does, never its answer (every query returns
// a superset that the caller filters exactly), so this bound is free to apply.
double MinGridCell(double width, double height);

class World {
 public:
  static Result<World> Compile(const ScenarioSpec& spec);

  const ScenarioSpec& spec() const { return spec_; }
  double width() const { return spec_.width; }
  double height() const { return spec_.height; }
  double diagonal() const { return diagonal_; }
  double robot_radius() const { return spec_.robot_radius; }
  double w_max_rad() const { return w_max_rad_; }
  const ControllerShape& controller() const { return controller_; }
  const std::vector<Capsule>& obstacles() const { return obstacles_; }
  Time lifetime_time() const { return StepsToTime(spec_.lifetime); }
  Time end_time() const { return StepsToTime(std::int64_t{spec_.lifetime} * spec_.generations); }
  Time checkpoint_period() const { return checkpoint_period_; }
  Time sun_period() const { return sun_period_; }  // 0: the sun never moves

  // Indices into obstacles() that a sensor ray of a robot at p may reach.
  std::span<const std::uint32_t> ObstaclesInSensorReach(Vec2 p) const {
    return sensor_grid_.Near(p);
  }

  // True if a robot disc centred at p overlaps a wall or an obstacle (touching is allowed).
  bool DiscHitsStatic(Vec2 p) const {
    const double r = spec_.robot_radius;
    if (p.x < r || p.y < r || p.x > spec_.width - r || p.y > spec_.height - r) return true;
    return !obstacles_.empty() && DiscHitsObstacle(p);
  }

 private:
  World() = default;
  bool DiscHitsObstacle(Vec2 p) const;

  ScenarioSpec spec_;
  double diagonal_ = 0.0;
  double w_max_rad_ = 0.0;
  ControllerShape controller_;
  std::vector<Capsule> obstacles_;
  Time checkpoint_period_ = 0;
  Time sun_period_ = 0;
  CapsuleGrid sensor_grid_;   // capsules within sensor range + radius of each cell
  CapsuleGrid contact_grid_;  // capsules a robot disc in the cell may touch
};

}  // namespace medea
