// CellSet's layout (engine/cell_set.h): 32-bit keys relative to a lifetime's first cell, the
// fallback to whole 64-bit cells when a cell lies too far from it, and the table's room across
// lifetimes; then a whole run whose robots jump across the largest arena, against the digest
// and the counts of the 64-bit-slot sets that came before.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "engine/cell_set.h"
#include "test_scenarios.h"
#include "test_simulation.h"

using namespace medea;

TEST_CASE("a cell set holds near cells in 4-byte slots at most three quarters full") {
  CellSet set;
  CHECK(set.bytes() == 0);
  for (std::uint64_t c = 0; c < 12; ++c) CHECK(set.Insert(1000000 + 7 * c));
  CHECK(set.bytes() == 16 * 4);  // 12 cells fit the first 16 slots
  CHECK(set.Insert(5));          // below the first cell, still within 2^31 of it
  CHECK(set.capacity() == 32);   // the 13th cell would fill more than three quarters
  CHECK(set.bytes() == 32 * 4);
  CHECK_FALSE(set.wide());
  CHECK_FALSE(set.Insert(1000000 + 7 * 3));
  CHECK(set.Contains(5));
  CHECK_FALSE(set.Contains(6));
  CHECK(set.size() == 13);
}

TEST_CASE("a cell set turns wide for a far cell and narrow again at its next lifetime") {
  const std::uint64_t first = 62500000000ULL / 2;  // mid-arena in the largest arena's cells
  const std::vector<std::uint64_t> edges = {first - (std::uint64_t{1} << 31),
                                            first + (std::uint64_t{1} << 31) - 2};
  CellSet set;
  set.Insert(first);
  for (std::uint64_t cell : edges) CHECK(set.Insert(cell));  // the farthest 32-bit keys
  CHECK_FALSE(set.wide());
  CHECK_FALSE(set.Contains(first + (std::uint64_t{1} << 31) - 1));
  CHECK(set.Insert(first + (std::uint64_t{1} << 31) - 1));  // one further: 64-bit slots
  CHECK(set.wide());
  CHECK(set.bytes() == 16 * 8);
  CHECK(set.Insert(0));
  CHECK(set.Sorted() == std::vector<std::uint64_t>{0, edges[0], first, edges[1], edges[1] + 1});
  set.Clear();
  CHECK_FALSE(set.wide());
  CHECK(set.bytes() == 16 * 4);
  CHECK(set.Insert(62500000000ULL - 1));
  CHECK(set.Sorted() == std::vector<std::uint64_t>{62500000000ULL - 1});
}

TEST_CASE("a cell set's hash and order are those of its cells, narrow or wide") {
  std::mt19937_64 rng(11);
  std::vector<std::uint64_t> cells;
  for (int i = 0; i < 300; ++i) cells.push_back(40000000000ULL + rng() % 5000);
  CellSet narrow, wide;
  wide.Insert(0);  // far below every other cell: wide from the second insertion
  wide.Insert(40000000000ULL + 5000);
  REQUIRE(wide.wide());
  narrow.Insert(0);
  narrow.Clear();  // the same cells without the far ones, in a narrow set
  std::set<std::uint64_t> brute;
  for (std::uint64_t c : cells) {
    CHECK(narrow.Insert(c) == brute.insert(c).second);
    wide.Insert(c);
  }
  CHECK_FALSE(narrow.wide());
  CHECK(narrow.Sorted() == std::vector<std::uint64_t>(brute.begin(), brute.end()));
  CellSet rebuilt;  // the far cells after the others
  for (std::uint64_t c : cells) rebuilt.Insert(c);
  rebuilt.Insert(40000000000ULL + 5000);
  rebuilt.Insert(0);
  CHECK(rebuilt.wide());
  CHECK(rebuilt.OrderFreeHash() == wide.OrderFreeHash());
  CHECK(rebuilt.Sorted() == wide.Sorted());
  CHECK(rebuilt.OrderFreeHash() != narrow.OrderFreeHash());
}

TEST_CASE("a cell set keeps its room for lifetimes alike and halves it after a short one") {
  CellSet set;
  for (std::uint64_t c = 0; c < 190; ++c) set.Insert(c * 3);
  CHECK(set.capacity() == 256);
  set.Clear();
  CHECK(set.capacity() == 256);  // 190 cells need the 256 slots again
  for (std::uint64_t c = 0; c < 48; ++c) set.Insert(c);
  set.Clear();
  CHECK(set.capacity() == 128);  // 48 <= 3/16 of 256
  for (std::uint64_t c = 0; c < 3; ++c) set.Insert(c);
  for (int lifetime = 0; lifetime < 8; ++lifetime) set.Clear();
  CHECK(set.capacity() == 16);  // never below the first capacity
  CHECK(set.bytes() == 16 * 4);
}

TEST_CASE("robots that jump across the largest arena count and digest as 64-bit sets did") {
  // v_max of the whole arena: every step can land thousands of rows from the lifetime's first
  // cell, past any 32-bit key. The reference is what main gave with 64-bit slots (commit
  // d5aa425): `medea run scenarios/two_suns.toml --seed 3` with these overrides, whose
  // `medea dump --kinds checkpoint,lifetime` reads the digest and the cells visited.
  Result<ScenarioSpec> spec = testing::ShippedScenario(
      "two_suns", {"robots.count=4", "world.width=1000000", "world.height=1000000",
                   "robots.v_max=1000000", "medea.lifetime=60", "run.generations=1"});
  REQUIRE(spec.ok());
  auto sim = testing::StartSimulation(*spec, 3, nullptr);
  sim->RunUntil(StepsToTime(60));  // the first lifetime, before its end is handled
  const std::vector<std::uint32_t> visited = {31, 21, 2, 2};
  bool any_wide = false;
  for (RobotId r = 0; r < 4; ++r) {
    CHECK(sim->coverage().visited(r) == visited[r]);
    any_wide = any_wide || sim->coverage().cells(r).wide();
  }
  CHECK(any_wide);
  // A snapshot here restores sets built in another order, with another base.
  const std::vector<std::uint8_t> state = sim->SaveState();
  auto restored = testing::RestoreSimulation(*spec, 3, nullptr, state);
  CHECK(restored->StateDigest() == sim->StateDigest());
  CHECK(restored->SaveState() == state);
  for (Simulation* run : {sim.get(), restored.get()}) {
    run->RunThroughCheckpoint(StepsToTime(60));
    CHECK(run->StateDigest() == 0xe7cddb4880c73ca6ULL);
  }
}
