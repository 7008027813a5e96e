// CellSet's layout (engine/cell_set.h): 2-byte keys of column and row offsets from a lifetime's
// first cell, the fallbacks to 4-byte keys and to whole 64-bit cells when a cell lies too far
// from it, and the table's room across lifetimes; then a whole run whose robots jump across the
// largest arena, against the digest and the counts of the 64-bit-slot sets that came before.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "engine/cell_set.h"
#include "test_scenarios.h"
#include "test_simulation.h"

using namespace medea;

namespace {

constexpr std::uint32_t kColumns = 250000;  // the largest documented arena, 1e6 px wide

// An independent OrderFreeHash: splitmix64's finaliser summed over the cells.
std::uint64_t ReferenceHash(const std::set<std::uint64_t>& cells) {
  std::uint64_t sum = 0;
  for (std::uint64_t x : cells) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ULL;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBULL;
    x ^= x >> 31;
    sum += x;
  }
  return sum;
}

}  // namespace

TEST_CASE("a cell set holds near cells in 2-byte slots at most seven eighths full") {
  CellSet set(100);
  CHECK(set.bytes() == 0);
  for (std::uint32_t c = 0; c < 14; ++c) CHECK(set.Insert(50 + c, 20 + c % 3));
  CHECK(set.width() == 2);
  CHECK(set.bytes() == 16 * 2);  // 14 cells fit the first 16 slots
  CHECK(set.Insert(std::uint64_t{5}));  // column 5 of row 0: 45 columns and 20 rows away
  CHECK(set.capacity() == 32);          // the 15th cell would fill more than 7/8: 16 * 1.5, rounded
  CHECK(set.bytes() == 32 * 2);
  CHECK_FALSE(set.Insert(53, 20));
  CHECK(set.Contains(5));
  CHECK(set.Contains(20 * 100 + 50));
  CHECK_FALSE(set.Contains(6));
  CHECK(set.size() == 15);
}

TEST_CASE("a cell set's 2-byte keys reach 128 columns and rows back and 127 on") {
  const std::uint32_t x0 = 1000, y0 = 500;
  CellSet set(kColumns);
  set.Insert(x0, y0);
  // The corners of the short keys' square, but its last corner: 2-byte keys.
  for (auto [x, y] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
           {x0 - 128, y0 - 128}, {x0 + 127, y0 - 128}, {x0 - 128, y0 + 127}, {x0 + 126, y0 + 127},
           {x0 + 127, y0 + 126}}) {
    CHECK(set.Insert(x, y));
  }
  CHECK(set.width() == 2);
  CHECK_FALSE(set.Contains(std::uint64_t{y0} * kColumns + x0 - 129));
  CHECK_FALSE(set.Contains(std::uint64_t{y0 + 128} * kColumns + x0));
  CHECK(set.Insert(x0 + 127, y0 + 127));  // the key that marks free slots: 4-byte keys
  CHECK(set.width() == 4);
  CHECK(set.size() == 7);
  CHECK(set.Contains(std::uint64_t{y0 - 128} * kColumns + x0 - 128));
  CHECK(set.Insert(x0 - 129, y0));  // near enough for 4 bytes
  CHECK(set.width() == 4);
  CellSet row_wrap(kColumns);  // a column left of the origin's is no column offset of 2^32 - 1
  row_wrap.Insert(0, 7);
  CHECK(row_wrap.Insert(kColumns - 1, 6));
  CHECK(row_wrap.width() == 4);
  CHECK(row_wrap.Sorted() == std::vector<std::uint64_t>{7ULL * kColumns - 1, 7ULL * kColumns});
}

TEST_CASE("a cell set widens for far cells and narrows again at its next lifetime") {
  const std::uint64_t first = 62500000000ULL / 2;  // mid-arena in the largest arena's cells
  const std::vector<std::uint64_t> edges = {first - (std::uint64_t{1} << 31),
                                            first + (std::uint64_t{1} << 31) - 2};
  CellSet set(kColumns);
  set.Insert(first);
  for (std::uint64_t cell : edges) CHECK(set.Insert(cell));  // the farthest 4-byte keys
  CHECK(set.width() == 4);
  CHECK_FALSE(set.Contains(first + (std::uint64_t{1} << 31) - 1));
  CHECK(set.Insert(first + (std::uint64_t{1} << 31) - 1));  // one further: 64-bit slots
  CHECK(set.wide());
  CHECK(set.bytes() == 16 * 8);
  CHECK(set.Insert(std::uint64_t{0}));
  CHECK(set.Sorted() == std::vector<std::uint64_t>{0, edges[0], first, edges[1], edges[1] + 1});
  set.Clear();
  CHECK(set.width() == 2);
  CHECK(set.bytes() == 16 * 2);
  CHECK(set.Insert(62500000000ULL - 1));
  CHECK(set.Sorted() == std::vector<std::uint64_t>{62500000000ULL - 1});
  // A set whose first far cell is too far for 4 bytes goes straight to 8.
  CellSet jump(kColumns);
  jump.Insert(std::uint64_t{0});
  jump.Insert(62500000000ULL - 1);
  CHECK(jump.wide());
  CHECK(jump.Sorted() == std::vector<std::uint64_t>{0, 62500000000ULL - 1});
}

TEST_CASE("a cell set's cells and hash are those of std::set at every width") {
  // Walks of growing reach: within 2-byte keys, then 4-byte, then 8-byte; each against std::set
  // and an independent hash, with the widths each reached.
  std::mt19937_64 rng(11);
  // (8,000 rows of 250,000 cells are 2e9, within 2^31 of the first cell.)
  const std::vector<std::uint64_t> reach = {100, 300, 8000, 250000};
  const std::vector<int> widths = {2, 4, 4, 8};
  for (std::size_t k = 0; k < reach.size(); ++k) {
    CellSet set(kColumns);
    std::set<std::uint64_t> brute;
    const std::uint64_t x0 = 125000, y0 = 125000;
    for (int i = 0; i < 3000; ++i) {
      const std::uint64_t x = x0 + rng() % reach[k] - reach[k] / 2;
      const std::uint64_t y = y0 + rng() % reach[k] - reach[k] / 2;
      const std::uint64_t cell = y * kColumns + x;
      CHECK(set.Insert(cell) == brute.insert(cell).second);
    }
    CHECK(set.width() == widths[k]);
    CHECK(set.size() == brute.size());
    CHECK(set.Sorted() == std::vector<std::uint64_t>(brute.begin(), brute.end()));
    CHECK(set.OrderFreeHash() == ReferenceHash(brute));
    for (std::uint64_t cell : brute) CHECK(set.Contains(cell));
  }
}

TEST_CASE("a cell set leaves its next lifetime room for half of its last") {
  CellSet set(kColumns);
  for (std::uint32_t c = 0; c < 190; ++c) set.Insert(1000 + c % 19, 1000 + c / 19);
  // 16, 32, 64, 112, 192 slots, then 336 at the 169th cell (7/8 of 192 is 168).
  CHECK(set.capacity() == 336);
  set.Clear();
  CHECK(set.capacity() == 112);  // 95 cells at most 7/8 full, rounded up to 16 slots
  CHECK(set.bytes() == 112 * 2);
  for (std::uint32_t c = 0; c < 190; ++c) set.Insert(3000 + c % 19, 1000 + c / 19);
  CHECK(set.capacity() == 336);  // from 112: 192 at the 99th cell, 336 at the 169th
  for (std::uint32_t c = 0; c < 3; ++c) set.Insert(std::uint64_t{c});
  CHECK(set.width() == 4);
  for (int lifetime = 0; lifetime < 8; ++lifetime) set.Clear();
  CHECK(set.capacity() == 16);  // never below one step of 16 slots
  CHECK(set.bytes() == 16 * 2);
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
