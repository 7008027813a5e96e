// The cell of a uniform grid that holds a coordinate, clamped to the grid: shared by every grid
// over the arena (robots, obstacles, snapshot, coverage).
#pragma once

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

}  // namespace medea
