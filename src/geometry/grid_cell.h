// The cell of a uniform grid that holds a coordinate, clamped to the grid: shared by every grid
// over the arena (robots, obstacles, snapshot, coverage).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace medea {

// Index in [0, cells) of the cell containing `scaled` = coordinate / cell size; coordinates
// before the grid (and NaN) map to cell 0, after it to the last cell. For scaled >= 0 truncation
// is the floor, so no libm call (std::floor is one on baseline x86-64): grids run this several
// times per robot and step.
// REQUIRES: cells >= 1.
inline int ClampedCell(double scaled, int cells) {
  if (!(scaled >= 0.0)) return 0;
  if (scaled >= cells) return cells - 1;
  return static_cast<int>(scaled);
}

// A uniform grid of square cells laid over a width x height arena: the cell size, how many
// columns and rows cover the arena, and the clamped cell of a coordinate.
struct GridLayout {
  double cell = 1.0;
  double inv_cell = 1.0;
  int nx = 1;
  int ny = 1;

  // REQUIRES: cell_size > 0.
  static GridLayout Cover(double width, double height, double cell_size) {
    GridLayout g;
    g.cell = cell_size;
    g.inv_cell = 1.0 / cell_size;
    g.nx = std::max(1, static_cast<int>(std::ceil(width * g.inv_cell)));
    g.ny = std::max(1, static_cast<int>(std::ceil(height * g.inv_cell)));
    return g;
  }
  int CellX(double x) const { return ClampedCell(x * inv_cell, nx); }
  int CellY(double y) const { return ClampedCell(y * inv_cell, ny); }
  std::size_t CellCount() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
};

}  // namespace medea
