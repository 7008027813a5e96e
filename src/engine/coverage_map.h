// CoverageMap: which 4 x 4 px cells each robot's centre visited during its current lifetime
// (the indicator "area covered" per robot per generation = visited cells / all cells). Each
// robot keeps a set of the cells it visited, so memory follows the lifetime (at most one new
// cell per step), not the arena.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "engine/storage_order.h"
#include "engine/cell_set.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

inline constexpr double kCoverageCell = 4.0;

// Cells of the coverage grid of an arena, counted in 64 bits (the largest documented arena has
// 6.25e10): the denominator of "area covered".
inline std::uint64_t CoverageCellCount(double width, double height) {
  const auto nx = static_cast<std::uint64_t>(std::ceil(width / kCoverageCell));
  const auto ny = static_cast<std::uint64_t>(std::ceil(height / kCoverageCell));
  return std::max<std::uint64_t>(1, nx) * std::max<std::uint64_t>(1, ny);
}

class CoverageMap {
 public:
  void Configure(double width, double height, std::uint32_t robot_count);

  // Marks the cell of p as visited by robot r. Inline, and first compared with the robot's last
  // cell: a robot moves at most a few px per step, so it is often still in the cell it marked
  // last, and the check then skips the probe of its set.
  void Visit(RobotId r, Vec2 p) {
    const std::uint32_t x = Column(p);
    const std::uint32_t y = Row(p);
    const std::uint64_t cell = Cell(x, y);
    if (cell == last_cell_[r]) return;
    last_cell_[r] = cell;
    cells_[r].Insert(x, y);
  }
  // Asks the memory for what Visit(r, p) will read, without changing anything.
  void Prefetch(RobotId r, Vec2 p) const {
    const std::uint32_t x = Column(p);
    const std::uint32_t y = Row(p);
    if (Cell(x, y) != last_cell_[r]) cells_[r].Prefetch(x, y);
  }
  std::uint32_t visited(RobotId r) const { return cells_[r].size(); }
  void Clear(RobotId r);  // a new lifetime starts
  // Moves the rows as RobotTable::Reorder does.
  void Reorder(const RowPermutation& rows);

  std::uint64_t total_cells() const {
    return static_cast<std::uint64_t>(nx_) * static_cast<std::uint64_t>(ny_);
  }
  // The cell of p, row-major (cy * columns + cx).
  std::uint64_t CellOf(Vec2 p) const { return Cell(Column(p), Row(p)); }
  // Robot r's visited cells (row-major indices cy * columns + cx), for the digest and snapshots.
  const CellSet& cells(RobotId r) const { return cells_[r]; }

  // Sets robot r's visited cells from a snapshot. False (and r's set left partly filled) if a
  // cell lies outside the grid or is repeated.
  bool Restore(RobotId r, std::span<const std::uint64_t> cells);

  // Heap bytes held: the sets' objects and slots, and the last cells, counting capacity.
  std::size_t bytes() const;

 private:
  std::uint32_t Column(Vec2 p) const {
    return static_cast<std::uint32_t>(ClampedCell(p.x / kCoverageCell, nx_));
  }
  std::uint32_t Row(Vec2 p) const {
    return static_cast<std::uint32_t>(ClampedCell(p.y / kCoverageCell, ny_));
  }
  std::uint64_t Cell(std::uint32_t x, std::uint32_t y) const {
    return std::uint64_t{y} * static_cast<std::uint64_t>(nx_) + x;
  }

  int nx_ = 1;
  int ny_ = 1;
  std::vector<CellSet> cells_;
  // Per robot: the cell it marked last in this lifetime, or kNoCell.
  std::vector<std::uint64_t> last_cell_;
  static constexpr std::uint64_t kNoCell = ~std::uint64_t{0};  // no cell of any grid
};

}  // namespace medea
