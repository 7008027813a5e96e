// CoverageMap: which 4 x 4 px cells each robot's centre visited during its current lifetime
// (the indicator "area covered" per robot per generation = visited cells / all cells).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

inline constexpr double kCoverageCell = 4.0;

// Cells of the coverage grid of an arena, counted in 64 bits: World::Compile refuses an arena
// with more than kMaxCoverageCells, so that a cell's index fits the map's 32-bit cells.
inline std::uint64_t CoverageCells(double width, double height) {
  const auto nx = static_cast<std::uint64_t>(std::ceil(width / kCoverageCell));
  const auto ny = static_cast<std::uint64_t>(std::ceil(height / kCoverageCell));
  return std::max<std::uint64_t>(1, nx) * std::max<std::uint64_t>(1, ny);
}
inline constexpr std::uint64_t kMaxCoverageCells = 0xFFFFFFFFu;

// The denominator of "area covered". REQUIRES: the arena passed World::Compile.
inline std::uint32_t CoverageCellCount(double width, double height) {
  return static_cast<std::uint32_t>(CoverageCells(width, height));
}

class CoverageMap {
 public:
  void Configure(double width, double height, std::uint32_t robot_count);

  // Marks the cell of p as visited by robot r. Inline, and first compared with the robot's last
  // cell: a robot moves at most a few px per step, so it is often still in the cell it marked
  // last, and the check then skips the load of its bitmap word (the bitmaps of 100 robots over
  // two_suns take 425 KB: that load missed the L1 cache often enough to show in perf).
  void Visit(RobotId r, Vec2 p) {
    const int cx = ClampedCell(p.x / kCoverageCell, nx_);
    const int cy = ClampedCell(p.y / kCoverageCell, ny_);
    const std::uint32_t cell = static_cast<std::uint32_t>(cy) * static_cast<std::uint32_t>(nx_) +
                               static_cast<std::uint32_t>(cx);
    if (cell == last_cell_[r]) return;
    last_cell_[r] = cell;
    std::uint64_t& word = bits_[words_per_robot_ * r + cell / 64];
    const std::uint64_t mask = std::uint64_t{1} << (cell % 64);
    if ((word & mask) == 0) {
      word |= mask;
      ++visited_[r];
    }
  }
  std::uint32_t visited(RobotId r) const { return visited_[r]; }
  void Clear(RobotId r);  // a new lifetime starts

  std::uint32_t total_cells() const {
    return static_cast<std::uint32_t>(nx_) * static_cast<std::uint32_t>(ny_);
  }

  // The bitmap of robot r's visited cells, as words (for the state digest and snapshots).
  std::span<const std::uint64_t> bits(RobotId r) const {
    return {bits_.data() + words_per_robot_ * r, words_per_robot_};
  }
  std::size_t words_per_robot() const { return words_per_robot_; }
  // Sets robot r's visited cells from a snapshot's bits(r). REQUIRES: words_per_robot() words.
  void Restore(RobotId r, std::span<const std::uint64_t> words);

 private:
  int nx_ = 1;
  int ny_ = 1;
  std::size_t words_per_robot_ = 0;
  std::vector<std::uint64_t> bits_;
  std::vector<std::uint32_t> visited_;
  // Per robot: the cell it marked last in this lifetime, or kNoCell.
  std::vector<std::uint32_t> last_cell_;
  static constexpr std::uint32_t kNoCell = ~std::uint32_t{0};
};

}  // namespace medea
