// The neighbour indexes of the robots (the snapshot of sensing and broadcast, the live grid of
// motion) against brute-force scans, in arenas from one cell to 1e6 x 1e6 px: both index kinds
// of each (dense tables while the arena has few cells per robot, sorted keys or hashed buckets
// past that) must answer exactly as a scan of every robot, with robots on cell borders and on
// the arena's edges.
#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/neighbour_snapshot.h"
#include "engine/spatial_grid.h"
#include "engine/world.h"
#include "geometry/grid_cell.h"
#include "numeric/random_stream.h"

using namespace medea;

namespace {

struct Arena {
  double width, height;
};
constexpr Arena kArenas[] = {{10, 10},     {1024, 530},  {20000, 300}, {1e5, 1e5},
                             {1e6, 1e6},   {1e6, 50},    {3e5, 7e5}};
constexpr std::uint32_t kRobotCounts[] = {1, 7, 60, 400};
constexpr double kReach = 68;  // two_suns' sensor range and two radii: the snapshot's cell

// The live grid's cell for two_suns' robots (radius 2.5), as SpeedCaches sizes it: two
// diameters, or MinGridCell.
double LiveGridCell(double width, double height) {
  return std::max(10.0, MinGridCell(width, height));
}

// Robots spread over the arena, a tight cluster (several per cell, so that the order within a
// cell matters), and robots exactly on cell borders and the arena's edges (and a hair either
// side of a border).
std::vector<Vec2> Positions(Arena a, double cell, std::uint32_t n, std::uint64_t seed) {
  RandomStream rng(seed, RandomPurpose::kPlacement, n);
  const Vec2 centre{rng.Uniform(0, a.width), rng.Uniform(0, a.height)};
  const auto border = [&](double side) {
    const double cells = std::floor(side / cell);
    double v = std::min(side, cell * static_cast<double>(rng.Below(static_cast<std::uint64_t>(cells) + 2)));
    switch (rng.Below(4)) {
      case 0: return std::nextafter(v, -1.0) < 0 ? v : std::nextafter(v, -1.0);
      case 1: return std::nextafter(v, side + 1) > side ? v : std::nextafter(v, side + 1);
      case 2: return rng.Coin() ? 0.0 : side;
      default: return v;
    }
  };
  std::vector<Vec2> out(n);
  for (std::uint32_t r = 0; r < n; ++r) {
    switch (r % 3) {
      case 0: out[r] = {rng.Uniform(0, a.width), rng.Uniform(0, a.height)}; break;
      case 1:
        out[r] = {std::clamp(centre.x + rng.Uniform(-40, 40), 0.0, a.width),
                  std::clamp(centre.y + rng.Uniform(-40, 40), 0.0, a.height)};
        break;
      default: out[r] = {border(a.width), border(a.height)}; break;
    }
  }
  return out;
}

// Every robot moved by up to 3 px in each axis, kept in the arena: the next step's positions.
void Jiggle(Arena a, std::vector<Vec2>* positions, RandomStream* rng) {
  for (Vec2& p : *positions) {
    p = {std::clamp(p.x + rng->Uniform(-3, 3), 0.0, a.width),
         std::clamp(p.y + rng->Uniform(-3, 3), 0.0, a.height)};
  }
}

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// What a snapshot query must visit: per grid row of the square of half-side radius around p
// that holds any, the robots of the row's cells in that square, by cell then robot id.
std::vector<std::vector<RobotId>> ExpectedRuns(const GridLayout& g, const std::vector<Vec2>& pos,
                                               Vec2 p, double radius) {
  const int x0 = g.CellX(p.x - radius), x1 = g.CellX(p.x + radius);
  std::vector<std::vector<RobotId>> runs;
  for (int cy = g.CellY(p.y - radius); cy <= g.CellY(p.y + radius); ++cy) {
    std::vector<RobotId> run;
    for (RobotId r = 0; r < pos.size(); ++r) {
      const int cx = g.CellX(pos[r].x);
      if (g.CellY(pos[r].y) == cy && cx >= x0 && cx <= x1) run.push_back(r);
    }
    std::stable_sort(run.begin(), run.end(),
                     [&](RobotId a, RobotId b) { return g.CellX(pos[a].x) < g.CellX(pos[b].x); });
    if (!run.empty()) runs.push_back(run);
  }
  return runs;
}

// One query against the scan; returns false (after failing a check) on the first difference.
bool QueryMatches(const NeighbourSnapshot& snapshot, const GridLayout& g,
                  const std::vector<Vec2>& pos, Vec2 p, double radius) {
  // Asking for a query's memory ahead (the broadcasts do, some senders ahead) must change no
  // query and stay within the snapshot's arrays, at the edges and outside the arena too.
  snapshot.PrefetchRowsAround(p, radius);
  std::vector<std::vector<RobotId>> runs;
  bool slots_hold_positions = true;
  snapshot.ForEachRunAround(p, radius, [&](std::uint32_t begin, std::uint32_t end) {
    std::vector<RobotId>& run = runs.emplace_back();
    for (std::uint32_t slot = begin; slot < end; ++slot) {
      const RobotId r = snapshot.ids()[slot];
      run.push_back(r);
      slots_hold_positions = slots_hold_positions && r < pos.size() &&
                             snapshot.slot_of(r) == slot && SameBits(snapshot.xs()[slot], pos[r].x) &&
                             SameBits(snapshot.ys()[slot], pos[r].y) &&
                             snapshot.xs_float()[slot] == static_cast<float>(pos[r].x) &&
                             snapshot.ys_float()[slot] == static_cast<float>(pos[r].y);
    }
  });
  // The contract callers rely on: every robot within radius is visited.
  bool covers = true;
  for (RobotId r = 0; r < pos.size(); ++r) {
    const double dx = pos[r].x - p.x, dy = pos[r].y - p.y;
    if (dx * dx + dy * dy > radius * radius) continue;
    covers = covers && std::any_of(runs.begin(), runs.end(), [r](const std::vector<RobotId>& run) {
               return std::find(run.begin(), run.end(), r) != run.end();
             });
  }
  CHECK(slots_hold_positions);
  CHECK(covers);
  const std::vector<std::vector<RobotId>> expected = ExpectedRuns(g, pos, p, radius);
  CHECK(runs == expected);
  return slots_hold_positions && covers && runs == expected;
}

// Queries around robots (the first 60: every kind of position) and at random points (some
// outside the arena), at the radii the engine uses and more.
bool AllQueriesMatch(const NeighbourSnapshot& snapshot, const GridLayout& g, Arena a,
                     const std::vector<Vec2>& pos, RandomStream* rng) {
  std::vector<Vec2> centres(pos.begin(), pos.begin() + std::min<std::ptrdiff_t>(60, std::ssize(pos)));
  for (int i = 0; i < 20; ++i) {
    centres.push_back({rng->Uniform(-100, a.width + 100), rng->Uniform(-100, a.height + 100)});
  }
  for (const Vec2 p : centres) {
    for (const double radius : {7.0, 32.0, g.cell, 2.5 * g.cell}) {
      if (!QueryMatches(snapshot, g, pos, p, radius)) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("snapshot queries visit exactly the robots a scan finds, in dense and sparse arenas",
          "[sparse]") {
  int dense = 0, sparse = 0;
  for (const Arena a : kArenas) {
    const double cell = std::max(kReach, MinGridCell(a.width, a.height));
    const GridLayout g = GridLayout::Cover(a.width, a.height, cell);
    for (const std::uint32_t n : kRobotCounts) {
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        INFO("arena " << a.width << " x " << a.height << ", " << n << " robots, seed " << seed);
        std::vector<Vec2> pos = Positions(a, cell, n, seed);
        NeighbourSnapshot snapshot;
        snapshot.Configure(a.width, a.height, cell, n);
        ++(snapshot.sparse() ? sparse : dense);
        RandomStream rng(seed, RandomPurpose::kPlacement, 1000 + n);
        snapshot.Rebuild(pos);
        REQUIRE(AllQueriesMatch(snapshot, g, a, pos, &rng));
        // Rebuilt after small moves (the next step: nearly the last order), then for positions
        // in another order altogether (a restored run: any order).
        for (int step = 0; step < 3; ++step) {
          Jiggle(a, &pos, &rng);
          snapshot.Rebuild(pos);
          REQUIRE(AllQueriesMatch(snapshot, g, a, pos, &rng));
        }
        std::reverse(pos.begin(), pos.end());
        snapshot.Rebuild(pos);
        REQUIRE(AllQueriesMatch(snapshot, g, a, pos, &rng));
      }
    }
  }
  CHECK(dense > 0);
  CHECK(sparse > 0);
}

TEST_CASE("the live grid's contact test agrees with a scan, with one bucket per cell or hashed",
          "[sparse]") {
  int unhashed = 0, hashed = 0;
  for (const Arena a : kArenas) {
    const double cell = LiveGridCell(a.width, a.height);
    for (const std::uint32_t n : kRobotCounts) {
      INFO("arena " << a.width << " x " << a.height << ", " << n << " robots");
      std::vector<Vec2> pos = Positions(a, cell, n, 3);
      SpatialGrid grid;
      grid.Reset(a.width, a.height, cell, n);
      ++(grid.hashed() ? hashed : unhashed);
      for (RobotId r = 0; r < n; ++r) grid.Insert(r, pos[r]);
      RandomStream rng(3, RandomPurpose::kPlacement, 2000 + n);
      for (int step = 0; step < 4; ++step) {
        int mismatches = 0;
        for (RobotId self = 0; self < n; ++self) {
          for (const double distance : {5.0, 5.1, 40.0, 2.0 * cell}) {
            bool scan = false;
            for (RobotId r = 0; r < n; ++r) {
              const double dx = pos[r].x - pos[self].x, dy = pos[r].y - pos[self].y;
              scan = scan || (r != self && dx * dx + dy * dy < distance * distance);
            }
            mismatches += grid.AnyOtherWithin(pos[self], distance, self) != scan;
          }
        }
        CHECK(mismatches == 0);
        Jiggle(a, &pos, &rng);
        for (RobotId r = 0; r < n; ++r) grid.Move(r, pos[r]);
      }
    }
  }
  CHECK(unhashed > 0);
  CHECK(hashed > 0);
}

TEST_CASE("at the shipped density the live grid's memory follows the robots", "[sparse]") {
  // two_suns' 100 robots in 1024 x 530 px, and the same density for larger swarms: cells of two
  // diameters are about 55 per robot there, whose heads alone would take over 200 bytes per robot.
  for (const std::uint32_t n : {100u, 1000u, 10000u}) {
    const double scale = std::sqrt(n / 100.0);
    const double width = 1024 * scale, height = 530 * scale;
    const double cell = LiveGridCell(width, height);
    SpatialGrid grid;
    grid.Reset(width, height, cell, n);
    INFO(n << " robots: " << grid.bytes() << " bytes");
    CHECK(grid.hashed());
    CHECK(grid.bytes() <= std::size_t{n} * 64);
  }
}
