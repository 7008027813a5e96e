// Consensus classes (replay/consensus.h) on hand-made poses through the library's entry point,
// and on a real short two_suns log re-run (replay/consensus_run.h).
#include <catch2/catch.hpp>

#include "replay/consensus.h"
#include "replay/consensus_run.h"
#include "replay_test_util.h"

namespace medea {
namespace {

constexpr double kWidth = 1024.0;
constexpr double kHeight = 530.0;
constexpr Vec2 kEastSun{974.0, 265.0};

SwarmPoses Swarm(std::vector<Vec2> active) {
  return SwarmPoses{kWidth, kHeight, kEastSun, std::move(active)};
}

// n robots on a small grid around `centre`, `spacing` px apart.
std::vector<Vec2> Clump(Vec2 centre, int n, double spacing = 6.0) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    points.push_back({centre.x + spacing * (i % 5 - 2), centre.y + spacing * (i / 5 - 2)});
  }
  return points;
}

std::vector<Vec2> Uniform() {
  std::vector<Vec2> points;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 6; ++j) points.push_back({51.2 + 102.4 * i, 44.0 + 88.0 * j});
  }
  return points;
}

ConsensusMoment Classify(const std::vector<Vec2>& active) {
  return ClassifySwarm(Swarm(active), Swarm(active), ConsensusThresholds{});
}

TEST_CASE("robots gathered at the sun are toward it", "[consensus]") {
  const ConsensusMoment m = Classify(Clump({950.0, 265.0}, 20));
  CHECK(m.cls == ConsensusClass::kToward);
  CHECK(m.active == 20);
  CHECK(m.share_toward == 1.0);
  CHECK(m.distance_median < 40.0);
  CHECK(m.groups == 1);
}

TEST_CASE("robots at the opposite wall are away from the sun", "[consensus]") {
  std::vector<Vec2> west = Clump({20.0, 100.0}, 10);
  const std::vector<Vec2> more = Clump({20.0, 400.0}, 10);
  west.insert(west.end(), more.begin(), more.end());
  const ConsensusMoment m = Classify(west);
  CHECK(m.cls == ConsensusClass::kAway);
  CHECK(m.share_away == 1.0);
  CHECK(m.distance_q1 > 900.0);
}

TEST_CASE("two groups far apart, neither a majority in one region, are double", "[consensus]") {
  std::vector<Vec2> two = Clump({950.0, 265.0}, 12);  // at the sun
  const std::vector<Vec2> far = Clump({30.0, 265.0}, 12);  // at the opposite wall
  two.insert(two.end(), far.begin(), far.end());
  const ConsensusMoment m = Classify(two);
  CHECK(m.cls == ConsensusClass::kDouble);
  CHECK(m.groups == 2);
  CHECK(m.share_toward == 0.5);
  CHECK(m.share_away == 0.5);
}

TEST_CASE("two groups that were not there a moment before are not double", "[consensus]") {
  std::vector<Vec2> two = Clump({500.0, 60.0}, 10);
  const std::vector<Vec2> other = Clump({500.0, 470.0}, 10);
  two.insert(two.end(), other.begin(), other.end());
  CHECK(Classify(two).cls == ConsensusClass::kDouble);
  const ConsensusMoment unstable = ClassifySwarm(Swarm(two), Swarm(Uniform()), ConsensusThresholds{});
  CHECK(unstable.cls == ConsensusClass::kMisc);
}

TEST_CASE("robots spread over the arena are misc", "[consensus]") {
  const ConsensusMoment m = Classify(Uniform());
  CHECK(m.cls == ConsensusClass::kMisc);
  CHECK(m.active == 60);
  CHECK(m.share_toward + m.share_middle + m.share_away == Approx(1.0));
  CHECK(m.groups == 0);
}

TEST_CASE("no active robot is extinction", "[consensus]") {
  const ConsensusMoment m = Classify({});
  CHECK(m.cls == ConsensusClass::kExtinction);
  CHECK(m.active == 0);
}

TEST_CASE("the thresholds move the class boundaries", "[consensus]") {
  const std::vector<Vec2> middle = Clump({600.0, 265.0}, 20);  // 374 px from the sun
  CHECK(Classify(middle).cls == ConsensusClass::kMisc);
  ConsensusThresholds wide;
  REQUIRE(SetConsensusThreshold("near=0.4", &wide).ok());
  CHECK(ClassifySwarm(Swarm(middle), Swarm(middle), wide).cls == ConsensusClass::kToward);
}

TEST_CASE("threshold assignments are checked", "[consensus]") {
  ConsensusThresholds t;
  Result<Ok> unknown = SetConsensusThreshold("nearby=0.3", &t);
  REQUIRE_FALSE(unknown.ok());
  CHECK_THAT(unknown.error(), Catch::Contains("unknown threshold 'nearby'"));
  CHECK_FALSE(SetConsensusThreshold("near", &t).ok());
  CHECK_FALSE(SetConsensusThreshold("near=abc", &t).ok());
  CHECK_FALSE(SetConsensusThreshold("near=-1", &t).ok());
  CHECK(t.near == 0.25);
  REQUIRE(SetConsensusThreshold("far=0.2", &t).ok());
  CHECK_FALSE(CheckConsensusThresholds(t).ok());  // near must stay below far
  CHECK(ConsensusThresholdsText(ConsensusThresholds{}) ==
        "near=0.25,far=0.75,majority=0.5,group_link=0.05,group_share=0.2,stable=0.25");
}

TEST_CASE("single-linkage groups chain through neighbours", "[consensus]") {
  const std::vector<Vec2> chain = {{0, 0}, {10, 0}, {20, 0}, {100, 0}, {105, 3}};
  CHECK(GroupSizes(chain, 10.0) == std::vector<std::uint32_t>{3, 2});
  CHECK(GroupSizes(chain, 9.0) == std::vector<std::uint32_t>{2, 1, 1, 1});
}

TEST_CASE("the default moments are each sun period's end and the run's end", "[consensus]") {
  CHECK(DefaultConsensusGenerations(150, 50) == std::vector<std::uint32_t>{49, 99, 149});
  CHECK(DefaultConsensusGenerations(4, 2) == std::vector<std::uint32_t>{1, 3});
  CHECK(DefaultConsensusGenerations(10, 0) == std::vector<std::uint32_t>{9});
}

TEST_CASE("a real two_suns log is classified from its re-run", "[consensus]") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 4);
  const std::string path = testing::ReplayTempPath("consensus.mlog");
  testing::WriteEvents(path, testing::RunHeader(spec, 3), testing::RunEvents(spec, 3));
  ConsensusOptions options;
  options.log_path = path;
  Result<ConsensusReport> report = RunConsensus(options);
  REQUIRE(report.ok());
  CHECK_FALSE(report->rerun.divergence);
  REQUIRE(report->rows.size() == 2);
  CHECK(report->rows[0].generation == 1);
  CHECK(report->rows[1].generation == 3);
  CHECK(report->rows[1].time == 4 * StepsToTime(spec.lifetime));
  for (const ConsensusRow& row : report->rows) {
    CHECK(row.moment.active <= spec.robot_count);
    if (row.moment.active > 0) {
      CHECK(row.moment.share_toward + row.moment.share_middle + row.moment.share_away ==
            Approx(1.0));
    }
  }
  const std::string csv = ConsensusCsv(report->rows);
  CHECK(csv.rfind("generation,step,class,active,share_toward", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 3);
  // The same log gives the same report.
  Result<ConsensusReport> again = RunConsensus(options);
  REQUIRE(again.ok());
  CHECK(ConsensusCsv(again->rows) == csv);

  options.generations = {4};
  Result<ConsensusReport> past = RunConsensus(options);
  REQUIRE_FALSE(past.ok());
  CHECK_THAT(past.error(), Catch::Contains("past the run's last generation, 3"));
}

TEST_CASE("a scenario without a sun has no consensus classes", "[consensus]") {
  ScenarioSpec spec = testing::SmallTwoSuns(10, 2);
  spec.sun_positions.clear();
  spec.sun_switch_every_generations = 0;
  spec.inputs = {InputGroup::kProximity};
  const std::string path = testing::ReplayTempPath("consensus_no_sun.mlog");
  testing::WriteEvents(path, testing::RunHeader(spec, 1), testing::RunEvents(spec, 1));
  ConsensusOptions options;
  options.log_path = path;
  Result<ConsensusReport> report = RunConsensus(options);
  REQUIRE_FALSE(report.ok());
  CHECK_THAT(report.error(), Catch::Contains("has no sun"));
}

}  // namespace
}  // namespace medea
