#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "engine/simulation.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

std::vector<Event> RunEvents(const ScenarioSpec& spec, std::uint64_t seed,
                             std::size_t ask_ahead_from = RunOptions{}.ask_ahead_from) {
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  VectorSink sink;
  RunOptions options;
  options.seed = seed;
  options.ask_ahead_from = ask_ahead_from;
  auto sim = Simulation::Create(std::move(world.value()), options, &sink);
  REQUIRE(sim.ok());
  (*sim)->Run();
  return sink.events;
}

std::vector<std::uint64_t> Digests(const std::vector<Event>& events) {
  std::vector<std::uint64_t> out;
  for (const Event& e : events) {
    if (const auto* c = std::get_if<CheckpointEvent>(&e)) out.push_back(c->digest);
  }
  return out;
}

}  // namespace

TEST_CASE("the same seed twice gives identical events and digests", "[determinism]") {
  for (GenerationMode mode : {GenerationMode::kSynchronous, GenerationMode::kAsynchronous}) {
    ScenarioSpec spec = testing::SmallTwoSuns(20, 5);
    spec.generation_mode = mode;
    if (mode == GenerationMode::kAsynchronous) spec.period_drift = 0.01;
    const std::vector<Event> a = RunEvents(spec, 7);
    const std::vector<Event> b = RunEvents(spec, 7);
    REQUIRE(Digests(a).size() == 5);
    REQUIRE(a == b);
  }
}

// The log records one broadcast's receptions in receiver id order, whatever order the engine's
// grids visit robots in (so tuning a grid cannot change a log). Dense swarms, so broadcasts
// often reach several new receivers at once; with and without sensing fused into the radio pass
// (a radio radius beyond the sensor reach turns it off).
TEST_CASE("one broadcast's receptions are logged in receiver id order", "[determinism]") {
  for (const double radio : {32.0, 80.0}) {
    ScenarioSpec spec = testing::SmallTwoSuns(60, 3);
    spec.width = 300;
    spec.height = 200;
    spec.sun_positions = {{150, 100}};
    spec.radio_radius = radio;
    const std::vector<Event> events = RunEvents(spec, 3);
    std::size_t groups_with_several = 0;
    const ReceptionEvent* previous = nullptr;
    for (const Event& e : events) {
      const auto* r = std::get_if<ReceptionEvent>(&e);
      if (r == nullptr) continue;
      if (previous != nullptr && previous->time == r->time && previous->sender == r->sender) {
        CHECK(previous->receiver < r->receiver);
        groups_with_several += previous->receiver < r->receiver;
      }
      previous = r;
    }
    CHECK(groups_with_several > 20);
  }
}

// The speed caches are derived from the model state only (engine/speed_caches.h): dropping and
// rebuilding them between times, as a run restored from a snapshot does, changes no event.
TEST_CASE("rebuilding the speed caches between times changes nothing", "[determinism]") {
  for (const testing::DenseCase& c : testing::kDenseCases) {
    const ScenarioSpec spec = testing::DenseSpec(c, 4);
    const std::vector<Event> expected = RunEvents(spec, 5);
    Result<World> world = World::Compile(spec);
    REQUIRE(world.ok());
    VectorSink sink;
    RunOptions options;
    options.seed = 5;
    auto sim = Simulation::Create(std::move(world.value()), options, &sink);
    REQUIRE(sim.ok());
    // About once a step, at varying times between two steps.
    for (Time t = 1; (*sim)->RunUntil(t); t += 1300) (*sim)->RebuildSpeedCaches();
    REQUIRE(Digests(sink.events).size() == 4);
    REQUIRE(sink.events == expected);
  }
}

// A large swarm's broadcasts and moves ask the memory for robots ahead (RunOptions::
// ask_ahead_from), which must change nothing: here every batch asks ahead, in the dense cases
// and in an energy scenario (moves in the shuffled order only, deaths among them).
TEST_CASE("asking the memory ahead changes nothing", "[determinism]") {
  constexpr std::size_t kNever = ~std::size_t{0};
  for (const testing::DenseCase& c : testing::kDenseCases) {
    const ScenarioSpec spec = testing::DenseSpec(c, 3);
    const std::vector<Event> never = RunEvents(spec, 5, kNever);
    REQUIRE(Digests(never).size() == 3);
    REQUIRE(RunEvents(spec, 5, 0) == never);
  }
  Result<ScenarioSpec> commons =
      testing::ShippedScenario("golden/commons_30x8", {"run.stop_at_extinction=true"});
  REQUIRE(commons.ok());
  const std::vector<Event> never = RunEvents(commons.value(), 3, kNever);
  const auto deaths = std::count_if(never.begin(), never.end(), [](const Event& e) {
    return std::holds_alternative<DeathEvent>(e);
  });
  CHECK(deaths > 0);
  REQUIRE(RunEvents(commons.value(), 3, 0) == never);
}

TEST_CASE("different seeds give different runs", "[determinism]") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 3);
  const std::vector<std::uint64_t> a = Digests(RunEvents(spec, 1));
  const std::vector<std::uint64_t> b = Digests(RunEvents(spec, 2));
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] != b[i]);
}

namespace {
// Keeps checkpoint digests only: a sink that sees much less than VectorSink.
class CheckpointSink final : public EventSink {
 public:
  void Record(const Event& event) override {
    if (const auto* c = std::get_if<CheckpointEvent>(&event)) digests.push_back(c->digest);
  }
  std::vector<std::uint64_t> digests;
};
}  // namespace

TEST_CASE("observing a run does not change it", "[determinism]") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 3);
  const std::vector<std::uint64_t> observed = Digests(RunEvents(spec, 5));
  RunOptions options;
  options.seed = 5;

  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  CheckpointSink checkpoints;
  auto sim = Simulation::Create(std::move(world.value()), options, &checkpoints);
  REQUIRE(sim.ok());
  (*sim)->Run();
  REQUIRE(checkpoints.digests == observed);

  Result<World> world2 = World::Compile(spec);
  REQUIRE(world2.ok());
  auto unobserved = Simulation::Create(std::move(world2.value()), options, nullptr);
  REQUIRE(unobserved.ok());
  (*unobserved)->Run();
  // The run ends right after its last checkpoint, so the final state is the one last digested.
  REQUIRE((*unobserved)->StateDigest() == observed.back());
}

TEST_CASE("asynchronous generations end at each robot's own time", "[determinism]") {
  ScenarioSpec spec = testing::SmallTwoSuns(20, 3);
  spec.generation_mode = GenerationMode::kAsynchronous;
  std::vector<Time> ends;
  for (const Event& e : RunEvents(spec, 3)) {
    if (const auto* s = std::get_if<SelectionEvent>(&e)) ends.push_back(s->time);
    if (const auto* s = std::get_if<InactiveEvent>(&e)) ends.push_back(s->time);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  // Synchronous would give exactly 3 distinct end times; offsets spread them out.
  CHECK(ends.size() > 10);
}

TEST_CASE("genome ids are unique and every birth names a parent that was received",
          "[determinism]") {
  const std::vector<Event> events = RunEvents(testing::SmallTwoSuns(30, 4), 11);
  std::set<GenomeId> born;
  std::map<RobotId, std::set<GenomeId>> received;
  for (const Event& e : events) {
    if (const auto* r = std::get_if<ReceptionEvent>(&e)) {
      CHECK(r->receiver != r->sender);
      CHECK(received[r->receiver].insert(r->genome).second);  // first reception only
      CHECK(r->sigma >= 0.01);
      CHECK(r->sigma <= 0.5);
    } else if (const auto* s = std::get_if<SelectionEvent>(&e)) {
      CHECK(received[s->robot].count(s->chosen) == 1);
      CHECK(s->candidates == received[s->robot].size());
      received[s->robot].clear();
    } else if (const auto* i = std::get_if<InactiveEvent>(&e)) {
      CHECK(received[i->robot].empty());
    } else if (const auto* b = std::get_if<BirthEvent>(&e)) {
      CHECK(born.insert(b->genome).second);
      CHECK(b->weights.size() == 67);
      for (double w : b->weights) {
        CHECK(w >= -1.0);
        CHECK(w <= 1.0);
      }
    }
  }
  CHECK(born.size() > 30);
}

TEST_CASE("the sigma coin's key is one-to-one for every receiver World accepts", "[determinism]") {
  std::set<std::uint64_t> keys;
  for (Time t : {Time{0}, Time{1}, kStep, StepsToTime(123456)}) {
    for (RobotId r : {RobotId{0}, RobotId{1}, RobotId{kMaxRobotCount - 1}}) {
      CHECK(keys.insert(SigmaCoinKey(t, r)).second);
    }
  }
  // What World's bound on robots.count prevents: one receiver more would alias the next time.
  CHECK(SigmaCoinKey(0, kMaxRobotCount) == SigmaCoinKey(1, 0));
}
