// The genome store in a whole run (engine/genome_store.h): every list entry refers to the
// weights its genome was born with, each slot counts exactly its holders, and a restored run
// shares one copy per genome again.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <vector>

#include "engine/simulation.h"
#include "test_scenarios.h"
#include "test_simulation.h"

using namespace medea;

namespace {

std::unique_ptr<Simulation> Start(const ScenarioSpec& spec, EventSink* sink) {
  return testing::StartSimulation(spec, 5, sink);
}

// The weights of every genome born so far, from the run's birth events.
std::map<GenomeId, std::vector<double>> BirthWeights(const std::vector<Event>& events) {
  std::map<GenomeId, std::vector<double>> out;
  for (const Event& e : events) {
    if (const auto* b = std::get_if<BirthEvent>(&e)) out[b->genome] = b->weights;
  }
  return out;
}

// Each slot's reference count is the number of entries that refer to it plus the robots whose
// current or previous weights it holds, and the store holds no slot that nothing refers to.
void CheckReferences(const RobotTable& robots) {
  std::map<GenomeSlot, std::uint32_t> holders;
  for (const GenomeList& list : robots.lists) {
    for (std::size_t i = 0; i < list.size(); ++i) ++holders[list.slot(i)];
  }
  for (RobotId r = 0; r < robots.count; ++r) {
    ++holders[robots.weights_slot[r]];
    ++holders[robots.previous_slot[r]];
  }
  for (const auto& [slot, count] : holders) REQUIRE(robots.genomes->References(slot) == count);
  CHECK(robots.genomes->live() == holders.size());
}

// The entries whose genome some robot carries refer to that robot's own slot.
void CheckCarriedEntriesShareTheRobotsSlot(const RobotTable& robots) {
  std::map<GenomeId, GenomeSlot> carried;
  for (RobotId r = 0; r < robots.count; ++r) {
    if (robots.genome[r] != kNoGenome) carried[robots.genome[r]] = robots.weights_slot[r];
  }
  std::size_t shared = 0;
  for (const GenomeList& list : robots.lists) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto found = carried.find(list.entry(i).id);
      if (found == carried.end()) continue;
      REQUIRE(list.slot(i) == found->second);
      ++shared;
    }
  }
  CHECK(shared > 0);
}

std::size_t DistinctListGenomes(const RobotTable& robots) {
  std::set<GenomeId> ids;
  for (const GenomeList& list : robots.lists) {
    for (std::size_t i = 0; i < list.size(); ++i) ids.insert(list.entry(i).id);
  }
  return ids.size();
}

}  // namespace

TEST_CASE("every list entry refers to the weights its genome was born with", "[genome_store]") {
  // Asynchronous generations: senders take new genomes while their receivers' lists go on.
  ScenarioSpec spec = testing::SmallDenseTwoSuns(6, 0);
  spec.generation_mode = GenerationMode::kAsynchronous;
  VectorSink sink;
  std::unique_ptr<Simulation> sim = Start(spec, &sink);
  std::size_t entries_seen = 0;
  bool replaced_sender_seen = false;
  // At the middle and near the end of each lifetime's span of time.
  for (std::uint32_t g = 1; g <= spec.generations; ++g) {
    const std::int64_t lifetime = spec.lifetime;
    for (const std::int64_t step : {lifetime / 2, lifetime - 1}) {
      REQUIRE(sim->RunUntil(StepsToTime(lifetime * (g - 1) + step)));
      const RobotTable& robots = sim->robots();
      const std::map<GenomeId, std::vector<double>> born = BirthWeights(sink.events);
      for (const GenomeList& list : robots.lists) {
        for (std::size_t i = 0; i < list.size(); ++i) {
          const GenomeCopy& copy = list.entry(i);
          const std::span<const double> w = list.weights(i);
          REQUIRE(std::vector<double>(w.begin(), w.end()) == born.at(copy.id));
          ++entries_seen;
          replaced_sender_seen = replaced_sender_seen || robots.genome[copy.sender] != copy.id;
        }
      }
      CheckReferences(robots);
      CheckCarriedEntriesShareTheRobotsSlot(robots);
      CHECK(robots.genomes->live() <= 2 * robots.count + DistinctListGenomes(robots));
    }
  }
  CHECK(entries_seen > 100);
  // Some entries outlived their sender's genome: they would fail above had they referred to
  // the sender's current weights.
  CHECK(replaced_sender_seen);
}

TEST_CASE("a restored run keeps one copy per genome its lists hold", "[genome_store]") {
  const ScenarioSpec spec = testing::SmallDenseTwoSuns(3, 0);
  std::unique_ptr<Simulation> original = Start(spec, nullptr);
  REQUIRE(original->RunThroughCheckpoint(StepsToTime(spec.lifetime + spec.lifetime / 2)));
  const std::vector<std::uint8_t> state = original->SaveState();
  std::unique_ptr<Simulation> restored = testing::RestoreSimulation(spec, 5, nullptr, state);
  const RobotTable& robots = restored->robots();
  REQUIRE(DistinctListGenomes(robots) > 0);
  CHECK(robots.genomes->live() == original->robots().genomes->live());
  CheckReferences(robots);
  CheckCarriedEntriesShareTheRobotsSlot(robots);
  CHECK(restored->StateDigest() == original->StateDigest());
  original->Run();
  restored->Run();
  CHECK(restored->StateDigest() == original->StateDigest());
}
