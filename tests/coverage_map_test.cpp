// The area covered (engine/coverage_map.h, engine/cell_set.h): the per-robot sets of visited
// cells against std::set over random walks, with the arena's clamping, lifetimes that clear
// them, and arenas of more than 2^32 cells.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "engine/cell_set.h"
#include "engine/coverage_map.h"

using namespace medea;

namespace {

// The cell of p as the brute force sees it: floor(coordinate / 4), clamped to the grid.
std::pair<std::int64_t, std::int64_t> BruteCell(Vec2 p, double width, double height) {
  const auto clamp = [](double v, double side) {
    const auto cells = static_cast<std::int64_t>(std::ceil(side / kCoverageCell));
    const auto c = static_cast<std::int64_t>(std::floor(v / kCoverageCell));
    return std::clamp<std::int64_t>(c, 0, std::max<std::int64_t>(cells, 1) - 1);
  };
  return {clamp(p.x, width), clamp(p.y, height)};
}

// Random walks of `robots` robots at up to 2 px per step (as two_suns' v_max), started anywhere
// and wandering past the walls now and then; every `lifetime` steps each robot's set is cleared.
void CheckWalks(double width, double height, std::uint32_t robots, int steps, int lifetime) {
  std::mt19937_64 rng(width * 7 + height);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  CoverageMap map;
  map.Configure(width, height, robots);
  CHECK(map.total_cells() == CoverageCellCount(width, height));
  std::vector<Vec2> at(robots);
  std::vector<std::set<std::pair<std::int64_t, std::int64_t>>> brute(robots);
  for (Vec2& p : at) p = {unit(rng) * width, unit(rng) * height};
  for (int step = 0; step < steps; ++step) {
    for (RobotId r = 0; r < robots; ++r) {
      if (step % lifetime == 0) {
        map.Clear(r);
        brute[r].clear();
      }
      const double angle = 6.283185307179586 * unit(rng);
      at[r] = {at[r].x + 2 * unit(rng) * std::cos(angle), at[r].y + 2 * unit(rng) * std::sin(angle)};
      map.Visit(r, at[r]);
      brute[r].insert(BruteCell(at[r], width, height));
      REQUIRE(map.visited(r) == brute[r].size());
    }
  }
  // The cells themselves, not only their number: row-major cy * columns + cx.
  const auto columns = static_cast<std::uint64_t>(std::ceil(width / kCoverageCell));
  for (RobotId r = 0; r < robots; ++r) {
    std::vector<std::uint64_t> expected;
    for (const auto& [cx, cy] : brute[r]) {
      expected.push_back(static_cast<std::uint64_t>(cy) * columns + static_cast<std::uint64_t>(cx));
    }
    std::sort(expected.begin(), expected.end());
    CHECK(map.cells(r).Sorted() == expected);
  }
}

}  // namespace

TEST_CASE("a cell set holds what std::set holds, through growth and clears") {
  std::mt19937_64 rng(5);
  CellSet set(250000);  // the largest arena's columns: its 6.25e10 cells
  std::set<std::uint64_t> brute;
  for (int round = 0; round < 4; ++round) {
    // Clustered cells (many repeats) and far ones (the high bits of large arenas).
    for (int i = 0; i < 3000; ++i) {
      const std::uint64_t cell = i % 3 == 0 ? rng() % 500 : rng() % 62500000000ULL;
      CHECK(set.Insert(cell) == brute.insert(cell).second);
    }
    REQUIRE(set.size() == brute.size());
    for (std::uint64_t cell : brute) CHECK(set.Contains(cell));
    CHECK_FALSE(set.Contains(62500000000ULL));
    CHECK(set.Sorted() == std::vector<std::uint64_t>(brute.begin(), brute.end()));
    CHECK(set.capacity() * 7 >= set.size() * 8);
    const std::size_t capacity = set.capacity();
    set.Clear();
    brute.clear();
    CHECK(set.size() == 0);
    CHECK(set.capacity() <= capacity);
    CHECK(set.Sorted().empty());
  }
}

TEST_CASE("a cell set's hash depends on its cells, not on the order they came in") {
  std::vector<std::uint64_t> cells(400);
  std::mt19937_64 rng(9);
  for (std::uint64_t& c : cells) c = rng() % 100000;
  CellSet forward, backward, one_off;
  for (std::uint64_t c : cells) forward.Insert(c);
  for (auto it = cells.rbegin(); it != cells.rend(); ++it) backward.Insert(*it);
  CHECK(forward.OrderFreeHash() == backward.OrderFreeHash());
  cells.back() = 100001;  // a cell no other is
  for (std::uint64_t c : cells) one_off.Insert(c);
  CHECK(one_off.size() == forward.size());
  CHECK(one_off.OrderFreeHash() != forward.OrderFreeHash());
}

TEST_CASE("the area covered counts the distinct cells of random walks, as std::set does") {
  SECTION("two_suns' arena, lifetimes of 400 steps") { CheckWalks(1024, 530, 5, 2000, 400); }
  SECTION("an arena whose side is no multiple of the cell") { CheckWalks(37.5, 21.0, 3, 1500, 700); }
  SECTION("the largest documented arena: more than 2^32 cells") {
    CheckWalks(1e6, 1e6, 4, 3000, 1000);
    CHECK(CoverageCellCount(1e6, 1e6) == 62500000000ULL);
  }
}

TEST_CASE("a coverage map restores from cells, and refuses cells outside the arena or repeated") {
  CoverageMap map;
  map.Configure(40, 40, 2);  // 10 x 10 cells
  const std::vector<std::uint64_t> cells = {3, 17, 99};
  REQUIRE(map.Restore(1, cells));
  CHECK(map.visited(1) == 3);
  CHECK(map.cells(1).Sorted() == cells);
  map.Visit(1, {13.0, 5.0});  // cell 1 * 10 + 3 = 13: new
  map.Visit(1, {14.0, 1.0});  // cell 3: restored, not counted again
  CHECK(map.visited(1) == 4);
  CHECK(map.visited(0) == 0);
  CHECK_FALSE(map.Restore(0, std::vector<std::uint64_t>{5, 100}));
  CHECK_FALSE(map.Restore(0, std::vector<std::uint64_t>{5, 5}));
}
