#include <catch2/catch.hpp>

#include "engine/motion.h"
#include "engine/simulation.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

// Every robot is clear of walls, obstacles and every other robot (touching allowed).
void RequireNoOverlap(const Simulation& sim) {
  const World& world = sim.world();
  const RobotTable& robots = sim.robots();
  const double contact = 2 * world.robot_radius();
  for (RobotId a = 0; a < robots.count; ++a) {
    REQUIRE_FALSE(world.DiscHitsStatic(robots.position[a]));
    for (RobotId b = a + 1; b < robots.count; ++b) {
      REQUIRE(LengthSquared(robots.position[a] - robots.position[b]) >= contact * contact);
    }
  }
}

}  // namespace

TEST_CASE("no robot ever ends inside an obstacle, a wall or another robot", "[motion]") {
  // Contact tests read the nearby lists of the sensing passes (Simulation's nearby_ids_) or, when
  // there are none, the grid: with proximity inputs and the radio (the lists of the fused pass),
  // without the radio, without proximity inputs (no lists), and with asynchronous clocks (lists
  // made stale by other robots' steps between a robot's own).
  enum Variant { kFused, kNoRadio, kNoProximity, kAsynchronous };
  for (const Variant variant : {kFused, kNoRadio, kNoProximity, kAsynchronous}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      INFO("variant " << variant << ", seed " << seed);
      ScenarioSpec spec = testing::SmallTwoSuns(250, 2);
      spec.obstacles = testing::ObstacleMap();
      spec.radio_radius = variant == kNoRadio ? 0 : 16;
      if (variant == kNoProximity) spec.inputs = {InputGroup::kSun};
      if (variant == kAsynchronous) {
        spec.generation_mode = GenerationMode::kAsynchronous;
        spec.period_drift = 0.3;
      }
      Result<World> world = World::Compile(spec);
      REQUIRE(world.ok());
      RunOptions options;
      options.seed = seed;
      auto sim = Simulation::Create(std::move(world.value()), options, nullptr);
      REQUIRE(sim.ok());
      RequireNoOverlap(**sim);
      for (Time t = kStep; (*sim)->RunUntil(t); t += kStep) RequireNoOverlap(**sim);
      RequireNoOverlap(**sim);
    }
  }
}

namespace {

// Robots placed by hand in an empty two_suns arena, outside any simulation.
struct Placed {
  explicit Placed(const std::vector<Vec2>& positions)
      : world(World::Compile(testing::SmallTwoSuns(static_cast<std::uint32_t>(positions.size()), 1))) {
    REQUIRE(world.ok());
    const auto n = static_cast<std::uint32_t>(positions.size());
    robots.Resize(n, world->controller().WeightCount(), 2, 0);
    grid.Reset(world->width(), world->height(), 70, n);
    for (RobotId r = 0; r < n; ++r) {
      robots.position[r] = positions[r];
      grid.Insert(r, positions[r]);
    }
  }
  Result<World> world;
  RobotTable robots;
  SpatialGrid grid;
};

}  // namespace

TEST_CASE("a blocked move retries 1 px shorter and a robot may touch a wall", "[motion]") {
  Placed p({{3.5, 100.0}});
  p.robots.SetHeading(0, 3.14159265358979323846);  // facing west, towards the wall at x = 0
  // Full speed (2 px) would end at x = 1.5, inside the wall; 1 px ends touching it.
  MoveRobot(*p.world, p.robots, p.grid, 0, 1.0, 0.0);
  CHECK(p.robots.position[0].x == Approx(2.5).margin(1e-12));
  CHECK(p.robots.position[0].y == Approx(100.0).margin(1e-12));
  // Touching the wall, no shorter move is free: the robot stays, and the rotation stands.
  const Vec2 before = p.robots.position[0];
  MoveRobot(*p.world, p.robots, p.grid, 0, 1.0, 0.5);
  CHECK(p.robots.position[0] == before);
  CHECK(p.robots.heading[0] != Approx(3.14159265358979323846));
}

TEST_CASE("robots block each other", "[motion]") {
  Placed p({{100.0, 100.0}, {106.5, 100.0}});  // 1.5 px gap between the discs
  p.robots.SetHeading(0, 0.0);
  MoveRobot(*p.world, p.robots, p.grid, 0, 1.0, 0.0);  // 2 px would overlap; 1 px fits
  CHECK(p.robots.position[0].x == Approx(101.0).margin(1e-12));
  CHECK(DiscCollides(*p.world, p.grid, {102.0, 100.0}, 0));
}
