// With pose_every K, the run's last moment has every robot's pose, in robot order, after the
// samples every K steps: where the run ended can be read from the log's own poses even when its
// length is not a multiple of K (docs/model.md, "Integer time").
#include <catch2/catch.hpp>

#include <vector>

#include "engine/simulation.h"
#include "test_scenarios.h"
#include "test_simulation.h"

using namespace medea;

namespace {

struct PosedRun {
  std::vector<PoseEvent> poses;
  std::vector<Vec2> final_positions;
  Time end = 0;
};

PosedRun RunWithPoses(const ScenarioSpec& spec, std::uint32_t pose_every,
                      std::uint64_t seed = 5) {
  VectorSink sink;
  std::unique_ptr<Simulation> sim = testing::StartSimulation(spec, seed, &sink, pose_every);
  sim->Run();
  PosedRun run;
  for (const Event& e : sink.events) {
    if (const auto* p = std::get_if<PoseEvent>(&e)) run.poses.push_back(*p);
  }
  run.final_positions = sim->robots().position;
  run.end = sim->now();
  return run;
}

// The last `robots` poses: one per robot, in robot order, at `time`, where each robot stands.
void CheckFinalPoses(const PosedRun& run, std::uint32_t robots, Time time) {
  REQUIRE(run.poses.size() > robots);
  const std::size_t first = run.poses.size() - robots;
  for (std::uint32_t r = 0; r < robots; ++r) {
    const PoseEvent& pose = run.poses[first + r];
    CHECK(pose.robot == r);
    CHECK(pose.time == time);
    CHECK(pose.x == run.final_positions[r].x);
    CHECK(pose.y == run.final_positions[r].y);
  }
  CHECK(run.poses[first - 1].time < time);  // nobody posed twice at the end
}

}  // namespace

TEST_CASE("the end of the last generation has every robot's pose", "[poses]") {
  // 3 generations of 100 steps, a pose every 70 steps: samples at steps 0, 70, ..., 280, and
  // the end at step 300, which is no multiple of 70.
  const ScenarioSpec spec = testing::SmallTwoSuns(12, 3);
  const PosedRun run = RunWithPoses(spec, 70);
  REQUIRE(run.end == StepsToTime(300));
  CHECK(run.poses.size() == std::size_t{12} * (5 + 1));
  CheckFinalPoses(run, 12, run.end);
  for (std::size_t i = 0; i + 12 < run.poses.size(); ++i) {
    CHECK(run.poses[i].time % StepsToTime(70) == 0);
  }
}

TEST_CASE("a run that stops at extinction has every robot's pose at that moment", "[poses]") {
  // No radio: nobody receives a genome, so every robot is inactive at the first generation's
  // end and the run stops there, before any step at that time.
  ScenarioSpec spec = testing::SmallTwoSuns(8, 4);
  spec.radio_radius = 0;
  spec.stop_at_extinction = true;
  const PosedRun run = RunWithPoses(spec, 30);
  REQUIRE(run.end == StepsToTime(100));
  CheckFinalPoses(run, 8, run.end);
}

TEST_CASE("a robot sampled in the step where the swarm dies out is not sampled twice",
          "[poses]") {
  // The golden commons case dies out at step 1010, by a death in the middle of that step's
  // batch; with a pose every step, each robot's pose at that time is its step's sample.
  Result<ScenarioSpec> spec =
      testing::ShippedScenario("golden/commons_30x8", {"run.stop_at_extinction=true"});
  REQUIRE(spec.ok());
  const PosedRun run = RunWithPoses(*spec, 1, 3);
  REQUIRE(run.end == StepsToTime(1010));
  CheckFinalPoses(run, spec->robot_count, run.end);
}

TEST_CASE("without pose_every there are no poses, at the end either", "[poses]") {
  CHECK(RunWithPoses(testing::SmallTwoSuns(6, 2), 0).poses.empty());
}
