// Where each robot's state sits in memory (its row: engine/storage_order.h) decides nothing: a
// run whose rows are shuffled, or sorted by place, at every step or every few, writes the same
// events, and the same state bytes wherever it stops, as a run whose rows are its robot ids.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/broadcast_filter.h"
#include "engine/simulation.h"
#include "engine/storage_order.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

// What a run writes: its events, and its saved state at each stop.
struct Trace {
  std::vector<Event> events;
  std::vector<std::vector<std::uint8_t>> states;
};

// stride: the time between two stops (RunUntil); 0: one call to the end.
Trace RunInStops(const ScenarioSpec& spec, const RunOptions& options, Time stride) {
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  Trace trace;
  VectorSink sink;
  auto sim = Simulation::Create(std::move(world.value()), options, &sink);
  REQUIRE(sim.ok());
  if (stride == 0) {
    (*sim)->Run();
  } else {
    for (Time t = stride; (*sim)->RunUntil(t); t += stride) {
      trace.states.push_back((*sim)->SaveState());
    }
  }
  trace.states.push_back((*sim)->SaveState());
  trace.events = std::move(sink.events);
  return trace;
}

struct RowPolicy {
  std::uint32_t every;  // steps per robot between two sorts
  bool shuffle;
  std::size_t ask_ahead_from;
  Time stride;
};
// Shuffled at every step and every third, once with every batch asking ahead; sorted by place;
// each with stops about once a step (an odd stride, so that stops fall between a step and the
// next) and without stops, so that a shuffled order also lives across generation ends.
constexpr RowPolicy kPolicies[] = {{1, true, ~std::size_t{0}, 1300}, {3, true, 0, 1300},
                                   {1, true, ~std::size_t{0}, 0},    {2, true, 0, 0},
                                   {1, false, ~std::size_t{0}, 0},   {5, false, 0, 2700}};

void RequireRowsChangeNothing(const ScenarioSpec& spec, std::uint64_t seed,
                              std::uint32_t pose_every = 0) {
  RunOptions ids;
  ids.seed = seed;
  ids.pose_every = pose_every;
  ids.sort_rows_every = 0;
  for (const RowPolicy& policy : kPolicies) {
    CAPTURE(spec.name, spec.robot_count, policy.every, policy.shuffle, policy.ask_ahead_from,
            policy.stride);
    const Trace expected = RunInStops(spec, ids, policy.stride);
    RunOptions rows = ids;
    rows.sort_rows_every = policy.every;
    rows.sort_rows_from = 0;
    rows.shuffle_rows = policy.shuffle;
    rows.ask_ahead_from = policy.ask_ahead_from;
    const Trace got = RunInStops(spec, rows, policy.stride);
    REQUIRE(std::count_if(expected.events.begin(), expected.events.end(), [](const Event& e) {
              return std::holds_alternative<CheckpointEvent>(e);
            }) > 0);
    REQUIRE(got.events.size() == expected.events.size());
    for (std::size_t i = 0; i < expected.events.size(); ++i) {
      CAPTURE(i);
      REQUIRE(got.events[i] == expected.events[i]);
    }
    REQUIRE(got.states.size() == expected.states.size());
    for (std::size_t i = 0; i < expected.states.size(); ++i) {
      CAPTURE(i);
      REQUIRE((got.states[i] == expected.states[i]));  // parenthesised: not printed in full
    }
  }
}

}  // namespace

TEST_CASE("a storage order is a permutation, and back to the identity", "[rows]") {
  StorageOrder order;
  order.Reset(5);
  CHECK(order.identity());
  const std::vector<std::uint32_t> reverse = {4, 3, 2, 1, 0};
  order.Reorder(reverse);
  CHECK_FALSE(order.identity());
  CHECK(order.id_of(0) == 4);
  CHECK(order.row_of(4) == 0);
  const std::vector<std::uint32_t> rotate = {1, 2, 3, 4, 0};  // row s gets row s + 1's robot
  order.Reorder(rotate);
  for (std::uint32_t row = 0; row < 5; ++row) {
    CHECK(order.id_of(row) == (8 - row) % 5);
    CHECK(order.row_of(order.id_of(row)) == row);
  }
  std::vector<int> column = {10, 11, 12, 13, 14};  // robot i's value, at row i
  RowPermutation(reverse).Apply(&column);
  RowPermutation(rotate).Apply(&column);
  for (std::uint32_t row = 0; row < 5; ++row) CHECK(column[row] == 10 + int(order.id_of(row)));
  order.Reorder(order.ToIdentity());
  CHECK(order.identity());
  std::vector<double> pairs = {0, 0.5, 1, 1.5, 2, 2.5};  // two elements per robot
  RowPermutation(std::vector<std::uint32_t>{2, 0, 1}).Apply(&pairs, 2);
  CHECK(pairs == std::vector<double>{2, 2.5, 0, 0.5, 1, 1.5});
  std::vector<int> empty;
  RowPermutation(reverse).Apply(&empty);
  CHECK(empty.empty());
}

TEST_CASE("the robots' rows change nothing in the dense swarms", "[rows][determinism]") {
  for (const testing::DenseCase& c : testing::kDenseCases) {
    RequireRowsChangeNothing(testing::DenseSpec(c, 3), 5);
  }
}

TEST_CASE("the robots' rows change nothing with poses and drifting clocks", "[rows][determinism]") {
  ScenarioSpec spec = testing::DenseSpec(testing::kDenseCases[0], 3);
  spec.generation_mode = GenerationMode::kAsynchronous;
  spec.period_drift = 0.02;  // each robot steps at times of its own: small batches
  RequireRowsChangeNothing(spec, 8, 3);
}

TEST_CASE("the robots' rows change nothing in a large swarm of clocks of its own",
          "[rows][determinism]") {
  // Over 128 robots the broadcast filter keeps its records per receiver and list epoch, and with
  // lifetimes of their own the lists' epochs differ: a sort must move them with their robots.
  ScenarioSpec spec = testing::DenseSpec(testing::kDenseCases[4], 3);
  REQUIRE(spec.robot_count > BroadcastFilter::kWholeSwarm);
  spec.generation_mode = GenerationMode::kAsynchronous;
  spec.period_drift = 0.02;
  RequireRowsChangeNothing(spec, 8);
}

TEST_CASE("the robots' rows change nothing in the shipped scenarios", "[rows][determinism]") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"golden/commons_30x8", {"run.stop_at_extinction=true"}},  // deaths within the moves
      {"golden/free_run_30x6", {}},
      {"golden/one_plus_one_online_4x40", {}},
      {"golden/one_plus_one_restart_4x40", {}},
      {"two_suns_real", {"run.generations=3"}},  // dropouts, stale sun, capped lists
  };
  for (const auto& [name, overrides] : cases) {
    Result<ScenarioSpec> spec = testing::ShippedScenario(name, overrides);
    REQUIRE(spec.ok());
    RequireRowsChangeNothing(spec.value(), 3);
  }
}
