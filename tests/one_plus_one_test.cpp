// (1+1)-ONLINE and (1+1)-RESTART-ONLINE (engine/one_plus_one.h), followed through their events:
// every challenger descends from the champion of the moment, a champion changes only for a
// better fitness, re-evaluations overwrite the champion's fitness, restarts come exactly when the
// re-evaluations run out, and the shipped scenario files parse to what the engine expects.
#include <catch2/catch.hpp>

#include <map>
#include <vector>

#include "engine/simulation.h"
#include "events/event_sink.h"
#include "replay/indicators.h"
#include "scenario/scenario_text.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

std::vector<Event> RunEvents(const ScenarioSpec& spec, std::uint64_t seed) {
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  VectorSink sink;
  RunOptions options;
  options.seed = seed;
  Result<std::unique_ptr<Simulation>> sim = Simulation::Create(std::move(world.value()), options, &sink);
  REQUIRE(sim.ok());
  (*sim)->Run();
  return sink.events;
}

// What the events say about one robot's champion.
struct Champion {
  GenomeId genome = kNoGenome;
  double fitness = 0.0;
  std::uint32_t reevaluations = 0;
};

struct Counts {
  std::uint32_t challengers = 0, reevaluations = 0, champions = 0, restarts = 0;
};

// Replays the algorithm's bookkeeping from the events and checks each step of it.
Counts CheckRun(const ScenarioSpec& spec, const std::vector<Event>& events) {
  const OnePlusOneSpec& o = spec.one_plus_one;
  const double most = o.evaluation_steps - o.recovery_steps;  // each step adds at most 1
  std::vector<Champion> champion(spec.robot_count);
  std::vector<GenomeId> running(spec.robot_count, kNoGenome);
  std::vector<std::uint8_t> restarting(spec.robot_count, 0);
  std::map<GenomeId, double> challenger_fitness;
  Counts counts;
  for (const Event& event : events) {
    if (const auto* b = std::get_if<BirthEvent>(&event)) {
      running[b->robot] = b->genome;
      REQUIRE(b->weights.size() == 18);
      for (double w : b->weights) REQUIRE(std::abs(w) <= o.weight_bound);
      if (b->cause == BirthCause::kSelection) {
        REQUIRE(b->parent == champion[b->robot].genome);  // the genealogy sees the champion
        continue;
      }
      REQUIRE(b->parent == kNoGenome);
      REQUIRE((b->cause == BirthCause::kInitial) == (b->time == 0));
      REQUIRE((b->cause == BirthCause::kRestart) == (restarting[b->robot] != 0));
      restarting[b->robot] = 0;
      champion[b->robot] = Champion{b->genome, 0.0, 0};
    } else if (const auto* e = std::get_if<EvaluationEvent>(&event)) {
      REQUIRE(e->fitness >= 0.0);
      REQUIRE(e->fitness <= most);
      Champion& c = champion[e->robot];
      if (e->role == EvaluationRole::kChampion) {
        REQUIRE(e->genome == c.genome);
        REQUIRE(e->reevaluations == ++c.reevaluations);
        c.fitness = e->fitness;  // overwritten
        ++counts.reevaluations;
      } else {
        REQUIRE(e->genome == running[e->robot]);  // the last genome born
        REQUIRE(e->genome != c.genome);
        challenger_fitness[e->genome] = e->fitness;
        ++counts.challengers;  // a ChampionEvent follows if it won
      }
    } else if (const auto* w = std::get_if<ChampionEvent>(&event)) {
      Champion& c = champion[w->robot];
      REQUIRE(w->previous == c.genome);
      REQUIRE(w->fitness == challenger_fitness.at(w->genome));
      REQUIRE(w->fitness > c.fitness);
      c = Champion{w->genome, w->fitness, 0};
      ++counts.champions;
    } else if (const auto* r = std::get_if<RestartEvent>(&event)) {
      REQUIRE(spec.algorithm == AlgorithmKind::kOnePlusOneRestartOnline);
      REQUIRE(champion[r->robot].reevaluations >= o.max_reevaluations);
      restarting[r->robot] = 1;
      ++counts.restarts;
    } else {
      REQUIRE_FALSE(std::holds_alternative<ReceptionEvent>(event));  // no radio
      REQUIRE_FALSE(std::holds_alternative<SelectionEvent>(event));
      REQUIRE_FALSE(std::holds_alternative<InactiveEvent>(event));
    }
  }
  return counts;
}

}  // namespace

TEST_CASE("(1+1)-RESTART-ONLINE: challengers descend from the champion, restarts when re-evaluations run out") {
  const ScenarioSpec spec = testing::SmallOnePlusOne(AlgorithmKind::kOnePlusOneRestartOnline, 120);
  const Counts counts = CheckRun(spec, RunEvents(spec, 5));
  CHECK(counts.challengers + counts.reevaluations == spec.robot_count * spec.generations);
  CHECK(counts.champions > 0);
  CHECK(counts.reevaluations > 0);
  CHECK(counts.restarts > 0);
}

TEST_CASE("(1+1)-ONLINE never restarts: its re-evaluations never run out") {
  const ScenarioSpec spec = testing::SmallOnePlusOne(AlgorithmKind::kOnePlusOneOnline, 120);
  const Counts counts = CheckRun(spec, RunEvents(spec, 5));
  CHECK(counts.restarts == 0);
  CHECK(counts.champions > 0);
  CHECK(counts.reevaluations > spec.robot_count * spec.one_plus_one.max_reevaluations);
}

TEST_CASE("(1+1): the same seed gives the same events, another seed others") {
  const ScenarioSpec spec = testing::SmallOnePlusOne(AlgorithmKind::kOnePlusOneRestartOnline, 20);
  CHECK(RunEvents(spec, 9) == RunEvents(spec, 9));
  CHECK(RunEvents(spec, 9) != RunEvents(spec, 10));
}

TEST_CASE("(1+1): the shipped scenarios parse to the author's values, and round-trip as text") {
  for (const char* name : {"one_plus_one_online", "one_plus_one_restart"}) {
    Result<ScenarioSpec> spec = testing::ShippedScenario(name);
    REQUIRE(spec.ok());
    CHECK(spec->lifetime == 150);
    CHECK(spec->radio_radius == 0.0);
    CHECK(spec->one_plus_one == OnePlusOneSpec{});
    CHECK(spec->robot_count == 10);
    Result<World> world = World::Compile(*spec);
    REQUIRE(world.ok());
    CHECK(world->controller().WeightCount() == 18);
    const std::string text = CanonicalScenarioText(*spec);
    ScenarioSource source;
    source.text = text;
    source.name = name;
    Result<ScenarioSpec> again = ParseScenario(source);
    INFO((again.ok() ? std::string() : again.error()));
    REQUIRE(again.ok());
    CHECK(*again == *spec);
  }
}

TEST_CASE("(1+1) indicators: champion fitness after each evaluation, challengers, distinct champions") {
  // Two robots, evaluations of 10 steps (G = 10000): robot 0's challenger wins in window 0, robot
  // 1 re-evaluates its champion; in window 1 robot 1 restarts and its challenger loses.
  const Time g = 10000;
  std::vector<GenerationRow> rows;
  IndicatorTracker tracker(g, 100, [&](const GenerationRow& row) { rows.push_back(row); });
  const std::vector<Event> events = {
      BirthEvent{0, 0, 0, kNoGenome, 0, 1.0, BirthCause::kInitial, {}},
      BirthEvent{0, 0, 1, 0, 1, 1.0, BirthCause::kSelection, {}},
      BirthEvent{0, 1, 2, kNoGenome, 0, 1.0, BirthCause::kInitial, {}},
      EvaluationEvent{g, 0, 1, EvaluationRole::kChallenger, 3.0, 0},
      ChampionEvent{g, 0, 1, 0, 3.0},
      EvaluationEvent{g, 1, 2, EvaluationRole::kChampion, 2.0, 1},
      RestartEvent{g, 1, 0},
      BirthEvent{g, 1, 3, kNoGenome, 0, 0.0001, BirthCause::kRestart, {}},
      BirthEvent{g, 1, 4, 3, 1, 0.0001, BirthCause::kSelection, {}},
      CheckpointEvent{g, 0, 2},
      EvaluationEvent{2 * g, 0, 1, EvaluationRole::kChampion, 2.5, 1},
      EvaluationEvent{2 * g, 1, 4, EvaluationRole::kChallenger, 0.0, 0},
      CheckpointEvent{2 * g, 0, 2},
  };
  for (const Event& e : events) tracker.Record(e);
  tracker.Finish();
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].active_robots == 2);
  CHECK(rows[0].champion_fitness_mean == 2.5);  // (3 + 2) / 2
  CHECK(rows[0].champion_fitness_best == 3.0);
  CHECK(rows[0].challenger_fitness_mean == 3.0);
  CHECK(rows[0].distinct_champions == 3.0);  // two first champions and one winner
  CHECK(rows[1].restarts == 1);
  CHECK(rows[1].champion_fitness_mean == 1.25);  // robot 0 re-evaluated 2.5, robot 1 restarted: 0
  CHECK(rows[1].champion_fitness_best == 2.5);
  CHECK(rows[1].challenger_fitness_mean == 0.0);
  CHECK(rows[1].distinct_champions == 4.0);  // and the restart's
}
