// Snapshots of the model state (engine/state_codec.h, Simulation::SaveState and Restore): a run
// restored from a snapshot emits exactly the events the original run emitted after it, and a
// snapshot decodes and encodes back to the same bytes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "engine/simulation.h"
#include "engine/state_codec.h"
#include "test_scenarios.h"
#include "test_simulation.h"

using namespace medea;

namespace {

struct Scenario {
  std::string name;
  ScenarioSpec spec;
};

std::vector<Scenario> Scenarios() {
  std::vector<Scenario> out;
  out.push_back({"synchronous two_suns", testing::SmallTwoSuns(30, 6)});
  ScenarioSpec async = testing::SmallTwoSuns(30, 6);
  async.generation_mode = GenerationMode::kAsynchronous;
  async.period_drift = 0.01;
  out.push_back({"asynchronous two_suns with drift", async});
  Result<ScenarioSpec> commons = testing::ShippedScenario(
      "commons", {"robots.count=40", "run.generations=6", "medea.lifetime=200"});
  REQUIRE(commons.ok());
  out.push_back({"commons", *commons});
  Result<ScenarioSpec> free_run = testing::ShippedScenario(
      "free_run_then_energy",
      {"robots.count=30", "run.generations=6", "medea.lifetime=200", "energy.from_generation=3"});
  REQUIRE(free_run.ok());
  out.push_back({"free_run_then_energy", *free_run});
  // The reality gap's state (dropouts under way, sun samples on their way) is in the snapshot.
  Result<ScenarioSpec> real = testing::ShippedScenario(
      "two_suns_real", {"run.generations=6", "medea.lifetime=200",
                        "reality_gap.dropout_per_minute=3"});
  REQUIRE(real.ok());
  out.push_back({"two_suns_real", *real});
  return out;
}

std::unique_ptr<Simulation> Start(const ScenarioSpec& spec, EventSink* sink) {
  return testing::StartSimulation(spec, 11, sink);
}

std::unique_ptr<Simulation> Restored(const ScenarioSpec& spec, EventSink* sink,
                                     const std::vector<std::uint8_t>& state) {
  return testing::RestoreSimulation(spec, 11, sink, state);
}

// The state of sim as version 1 of the encoding wrote it: the same bytes up to the visited
// cells, which version 1 held as one bitmap over the arena per robot. REQUIRES: a run without
// the reality gap, whose columns would follow the cells.
std::vector<std::uint8_t> AsVersion1(const Simulation& sim) {
  std::vector<std::uint8_t> state = sim.SaveState();
  const CoverageMap& coverage = sim.coverage();
  const std::uint32_t robots = sim.world().spec().robot_count;
  std::size_t cells_bytes = 0;
  for (RobotId r = 0; r < robots; ++r) cells_bytes += 8 * (1 + std::size_t{coverage.visited(r)});
  REQUIRE(state.size() > cells_bytes);
  ByteWriter out;
  for (std::size_t i = 0; i < state.size() - cells_bytes; ++i) out.U8(state[i]);
  const std::uint64_t words = (coverage.total_cells() + 63) / 64;
  out.U64(words);
  for (RobotId r = 0; r < robots; ++r) {
    std::vector<std::uint64_t> bitmap(words, 0);
    for (std::uint64_t cell : coverage.cells(r).Sorted()) bitmap[cell / 64] |= std::uint64_t{1} << (cell % 64);
    for (std::uint64_t word : bitmap) out.U64(word);
  }
  std::vector<std::uint8_t> v1 = out.Take();
  REQUIRE(v1[7] == 2);  // "DMSTATE" then the version
  v1[7] = 1;
  return v1;
}

}  // namespace

TEST_CASE("a run restored from a snapshot emits the rest of the original run", "[snapshot]") {
  for (const Scenario& scenario : Scenarios()) {
    SECTION(scenario.name) {
      VectorSink whole;
      Start(scenario.spec, &whole)->Run();
      // Snapshots at each checkpoint but the last, and at times between steps.
      const Time generation = StepsToTime(scenario.spec.lifetime);
      std::vector<Time> moments;
      for (std::uint32_t g = 1; g < scenario.spec.generations; ++g) moments.push_back(g * generation);
      moments.push_back(generation / 3 + 17);
      for (const Time at : moments) {
        VectorSink before;
        std::unique_ptr<Simulation> original = Start(scenario.spec, &before);
        REQUIRE(original->RunThroughCheckpoint(at));
        const std::vector<std::uint8_t> state = original->SaveState();
        VectorSink after;
        std::unique_ptr<Simulation> restored = Restored(scenario.spec, &after, state);
        CHECK(restored->SaveState() == state);
        CHECK(restored->StateDigest() == original->StateDigest());
        restored->Run();
        std::vector<Event> joined = before.events;
        joined.insert(joined.end(), after.events.begin(), after.events.end());
        INFO("snapshot at time " << at);
        REQUIRE(after.events.size() > 0);
        REQUIRE(joined == whole.events);
      }
    }
  }
}

TEST_CASE("a snapshot decodes and encodes back to the same bytes", "[snapshot]") {
  const ScenarioSpec spec = Scenarios()[2].spec;  // commons: energy, deaths, food away
  std::unique_ptr<Simulation> sim = Start(spec, nullptr);
  REQUIRE(sim->RunThroughCheckpoint(StepsToTime(3 * spec.lifetime)));
  const std::vector<std::uint8_t> state = sim->SaveState();
  std::unique_ptr<Simulation> once = Restored(spec, nullptr, state);
  std::unique_ptr<Simulation> twice = Restored(spec, nullptr, once->SaveState());
  REQUIRE(twice->SaveState() == state);
}

TEST_CASE("a snapshot of version 1 (bitmaps of visited cells) restores to the same state", "[snapshot]") {
  // Asynchronous generations, so that robots are mid-lifetime with many cells visited.
  const ScenarioSpec spec = Scenarios()[1].spec;
  VectorSink whole;
  Start(spec, &whole)->Run();
  VectorSink before;
  std::unique_ptr<Simulation> original = Start(spec, &before);
  REQUIRE(original->RunThroughCheckpoint(StepsToTime(3 * spec.lifetime)));
  std::uint32_t most = 0;
  for (RobotId r = 0; r < spec.robot_count; ++r) most = std::max(most, original->coverage().visited(r));
  REQUIRE(most > 20);
  VectorSink after;
  std::unique_ptr<Simulation> restored = Restored(spec, &after, AsVersion1(*original));
  CHECK(restored->SaveState() == original->SaveState());
  CHECK(restored->StateDigest() == original->StateDigest());
  restored->Run();
  std::vector<Event> joined = before.events;
  joined.insert(joined.end(), after.events.begin(), after.events.end());
  REQUIRE(joined == whole.events);
}

TEST_CASE("a damaged or foreign snapshot is refused with a reason", "[snapshot]") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 3);
  std::unique_ptr<Simulation> sim = Start(spec, nullptr);
  REQUIRE(sim->RunThroughCheckpoint(StepsToTime(spec.lifetime)));
  const std::vector<std::uint8_t> state = sim->SaveState();
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  const auto restore = [&](const ScenarioSpec& s, const std::vector<std::uint8_t>& bytes) {
    Result<World> w = World::Compile(s);
    REQUIRE(w.ok());
    return Simulation::Restore(std::move(w.value()), RunOptions{}, nullptr, bytes);
  };
  SECTION("cut short, at every length") {
    for (std::size_t n = 0; n < state.size(); n += 1 + n / 16) {
      auto r = restore(spec, std::vector<std::uint8_t>(state.begin(), state.begin() + n));
      REQUIRE_FALSE(r.ok());
    }
  }
  SECTION("with bytes after its end") {
    std::vector<std::uint8_t> longer = state;
    longer.push_back(0);
    auto r = restore(spec, longer);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "snapshot: snapshot has bytes after its end");
  }
  SECTION("from a run with more robots") {
    auto r = restore(testing::SmallTwoSuns(21, 3), state);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "snapshot: snapshot sizes differ from the run's");
  }
  SECTION("not a snapshot") {
    std::vector<std::uint8_t> other = state;
    other[0] ^= 1;
    auto r = restore(spec, other);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "snapshot: not a medea state snapshot (or of another version)");
  }
  SECTION("with its visited cells out of order") {
    // Mid-lifetime, robots have visited several cells. The last robot's cells end the snapshot
    // (no reality gap here): swap its last two.
    std::unique_ptr<Simulation> mid = Start(spec, nullptr);
    REQUIRE(mid->RunThroughCheckpoint(StepsToTime(spec.lifetime + spec.lifetime / 2)));
    REQUIRE(mid->coverage().visited(spec.robot_count - 1) >= 2);
    std::vector<std::uint8_t> swapped = mid->SaveState();
    std::swap_ranges(swapped.end() - 16, swapped.end() - 8, swapped.end() - 8);
    auto r = restore(spec, swapped);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "snapshot: snapshot has visited cells out of order or outside the arena");
  }
}
