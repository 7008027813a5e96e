// medea track's tables (replay/track.h, replay/track_csv.h) on a real small two_suns log, checked
// against what the log itself says: its pose events, its births and restarts, and the
// per-generation indicators computed from its events.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "engine/coverage_map.h"
#include "replay/indicators.h"
#include "replay/track.h"
#include "replay/track_csv.h"
#include "replay/weight_names.h"
#include "replay_test_util.h"

namespace medea {
namespace {

constexpr std::uint64_t kSeed = 3;
constexpr std::uint32_t kPoseEvery = 10;

// A perceptron two_suns that restarts robots after one inactive generation, with poses logged.
ScenarioSpec TrackSpec() {
  ScenarioSpec spec = testing::SmallDenseTwoSuns(4, 0);
  spec.hidden = 0;
  spec.restart_after_inactive_generations = 1;
  return spec;
}

struct TrackLog {
  std::string path;
  ScenarioSpec spec;
  std::vector<Event> events;
};

const TrackLog& Log() {
  static const TrackLog log = [] {
    TrackLog l{testing::ReplayTempPath("track.mlog"), TrackSpec(), {}};
    l.events = testing::RunEvents(l.spec, kSeed, kPoseEvery);
    testing::WriteEvents(l.path, testing::RunHeader(l.spec, kSeed, kPoseEvery), l.events);
    return l;
  }();
  return log;
}

TrackReport Track(const TrackRequest& request) {
  Result<TrackReport> report = RunTrack(Log().path, request);
  REQUIRE(report.ok());
  REQUIRE_FALSE(report->rerun.divergence);
  return std::move(report.value());
}

template <typename E>
std::vector<E> EventsOf(const std::vector<Event>& events) {
  std::vector<E> found;
  for (const Event& e : events) {
    if (const auto* x = std::get_if<E>(&e)) found.push_back(*x);
  }
  return found;
}

std::uint64_t Steps(const ScenarioSpec& spec) {
  return std::uint64_t{spec.lifetime} * spec.generations;
}

TEST_CASE("active per step matches the indicators at every generation's end", "[track]") {
  const TrackLog& log = Log();
  TrackRequest request;
  request.active = true;
  const TrackReport report = Track(request);
  REQUIRE(report.active.size() == Steps(log.spec));
  std::vector<GenerationRow> generations;
  Result<World> world = World::Compile(log.spec);
  REQUIRE(world.ok());
  IndicatorTracker indicators(world->lifetime_time(),
                              CoverageCellCount(world->width(), world->height()),
                              [&](const GenerationRow& row) { generations.push_back(row); });
  for (const Event& e : log.events) indicators.Record(e);
  indicators.Finish();
  REQUIRE(generations.size() == log.spec.generations);
  std::uint32_t some_active = 0;
  for (const ActiveRow& row : report.active) {
    CHECK(row.generation == row.step / log.spec.lifetime);
    const GenerationRow& g = generations[row.generation];
    // No energy here: a robot is active for the whole of a generation or none of it.
    CHECK(row.active == g.active_robots);
    some_active += row.active;
  }
  CHECK(some_active > 0);
}

TEST_CASE("sun distances are those of the log's own pose events", "[track]") {
  const TrackLog& log = Log();
  TrackRequest request;
  request.sun_distance = true;
  request.every = kPoseEvery;
  const TrackReport report = Track(request);
  const std::uint64_t samples = Steps(log.spec) / kPoseEvery;
  REQUIRE(report.sun_distance.size() == samples * log.spec.robot_count);
  std::map<std::pair<std::uint64_t, RobotId>, const SunDistanceRow*> rows;
  for (const SunDistanceRow& row : report.sun_distance) rows[{row.step, row.robot}] = &row;
  // The run's last moment adds every robot's pose after its last step, which has no row.
  const Time end = static_cast<Time>(Steps(log.spec)) * kStep;
  std::vector<PoseEvent> poses;
  std::size_t at_end = 0;
  for (const PoseEvent& pose : EventsOf<PoseEvent>(log.events)) {
    if (pose.time < end) poses.push_back(pose);
    at_end += pose.time == end ? 1 : 0;
  }
  CHECK(at_end == log.spec.robot_count);
  REQUIRE(poses.size() == report.sun_distance.size());
  for (const PoseEvent& pose : poses) {
    const std::uint64_t step = static_cast<std::uint64_t>(pose.time / kStep);
    const std::uint64_t generation = step / log.spec.lifetime;
    const Vec2 sun = log.spec.sun_positions[(generation / log.spec.sun_switch_every_generations) %
                                            log.spec.sun_positions.size()];
    const auto row = rows.find({step, pose.robot});
    REQUIRE(row != rows.end());
    CHECK(row->second->distance == Approx(Length(Vec2{pose.x, pose.y} - sun)).margin(1e-9));
  }
}

TEST_CASE("chosen weights are those of each birth, in its robot's generation", "[track]") {
  const TrackLog& log = Log();
  TrackRequest request;
  request.weights = {"sun_bearing->rotation", "sun_bearing->translation"};
  const TrackReport report = Track(request);
  std::vector<BirthEvent> births = EventsOf<BirthEvent>(log.events);
  const Time end = StepsToTime(static_cast<std::int64_t>(Steps(log.spec)));
  // The births at the end begin no generation of the run.
  const auto at_end = std::find_if(births.begin(), births.end(),
                                   [&](const BirthEvent& b) { return b.time == end; });
  REQUIRE(at_end != births.end());
  births.erase(at_end, births.end());
  REQUIRE(report.weights.size() == births.size());
  Result<World> world = World::Compile(log.spec);
  REQUIRE(world.ok());
  const std::vector<std::string> names = WeightNames(log.spec.inputs, world->controller());
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  for (std::size_t i = 0; i < births.size(); ++i) {
    const WeightRow& row = report.weights[i];
    CHECK(row.robot == births[i].robot);
    CHECK(row.genome == births[i].genome);
    CHECK(row.generation == births[i].time / StepsToTime(log.spec.lifetime));
    CHECK(row.generation < log.spec.generations);
    REQUIRE(row.values.size() == 2);
    CHECK(row.values[0] == births[i].weights[index("sun_bearing->rotation")]);
    CHECK(row.values[1] == births[i].weights[index("sun_bearing->translation")]);
  }
  const std::string csv = WeightsCsv(report);
  CHECK(csv.rfind("robot,generation,genome,sun_bearing->rotation,sun_bearing->translation\n", 0) ==
        0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(births.size() + 1));
}

TEST_CASE("restarts are the log's restart events", "[track]") {
  const TrackLog& log = Log();
  TrackRequest request;
  request.restarts = true;
  const TrackReport report = Track(request);
  std::vector<RestartEvent> restarts = EventsOf<RestartEvent>(log.events);
  const Time end = StepsToTime(static_cast<std::int64_t>(Steps(log.spec)));
  std::erase_if(restarts, [&](const RestartEvent& r) { return r.time == end; });
  REQUIRE_FALSE(restarts.empty());
  REQUIRE(report.restarts.size() == restarts.size());
  for (std::size_t i = 0; i < restarts.size(); ++i) {
    CHECK(report.restarts[i].robot == restarts[i].robot);
    CHECK(report.restarts[i].time == restarts[i].time);
    CHECK(report.restarts[i].generation == restarts[i].time / StepsToTime(log.spec.lifetime));
  }
  CHECK(RestartsCsv(report).rfind("robot,step,generation\n", 0) == 0);
}

TEST_CASE("a run stopped at extinction has no row past it", "[track]") {
  ScenarioSpec spec = testing::SmallTwoSuns(2, 6);  // 2 robots in 1024 x 530: nobody meets
  spec.stop_at_extinction = true;
  const std::string path = testing::ReplayTempPath("track_extinct.mlog");
  testing::WriteRunLog(path, spec, 1);
  TrackRequest request;
  request.active = true;
  const Result<TrackReport> report = RunTrack(path, request);
  REQUIRE(report.ok());
  REQUIRE_FALSE(report->active.empty());
  REQUIRE(report->active.size() < Steps(spec));
  CHECK(report->active.size() % spec.lifetime == 0);  // extinct at a generation end
  CHECK(report->active.back().active > 0);             // its last step still had robots
}

TEST_CASE("a step's physical duration adds a seconds column", "[track]") {
  TrackReport report;
  report.active = {{0, 0, 5}, {7, 0, 4}};
  report.restarts = {{2, StepsToTime(100), 1}};
  CHECK(ActiveCsv(report) == "step,generation,active\n0,0,5\n7,0,4\n");
  report.seconds_per_step = 0.2;
  CHECK(ActiveCsv(report) == "step,seconds,generation,active\n0,0.000000,0,5\n7,1.400000,0,4\n");
  CHECK(RestartsCsv(report) == "robot,step,seconds,generation\n2,100,20.000000,1\n");

  ScenarioSpec spec = testing::SmallTwoSuns(5, 1);
  spec.seconds_per_step = 0.2;
  const std::string path = testing::ReplayTempPath("track_seconds.mlog");
  testing::WriteRunLog(path, spec, 1);
  TrackRequest request;
  request.active = true;
  Result<TrackReport> timed = RunTrack(path, request);
  REQUIRE(timed.ok());
  CHECK(timed->seconds_per_step == 0.2);
  CHECK(ActiveCsv(*timed).rfind("step,seconds,generation,active\n0,0.000000,0,5\n", 0) == 0);
}

TEST_CASE("bad requests are refused before the re-run", "[track]") {
  TrackRequest request;
  request.weights = {"sun_bearing->rotation", "sun->rotation"};
  Result<TrackReport> unknown = RunTrack(Log().path, request);
  REQUIRE_FALSE(unknown.ok());
  CHECK_THAT(unknown.error(), Catch::Contains("--weights sun->rotation: no such weight"));
  CHECK_THAT(unknown.error(), Catch::Contains("sun_bearing->rotation, sun_distance->rotation"));

  TrackRequest never;
  never.sun_distance = true;
  never.every = 0;
  CHECK_FALSE(RunTrack(Log().path, never).ok());

  ScenarioSpec spec = testing::SmallTwoSuns(5, 1);
  spec.sun_positions.clear();
  spec.sun_switch_every_generations = 0;
  spec.inputs = {InputGroup::kProximity};
  const std::string path = testing::ReplayTempPath("track_no_sun.mlog");
  testing::WriteRunLog(path, spec, 1);
  TrackRequest distance;
  distance.sun_distance = true;
  Result<TrackReport> no_sun = RunTrack(path, distance);
  REQUIRE_FALSE(no_sun.ok());
  CHECK_THAT(no_sun.error(), Catch::Contains("--sun-distance: the scenario has no sun"));
}

}  // namespace
}  // namespace medea
