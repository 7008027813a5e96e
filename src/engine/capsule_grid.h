// CapsuleGrid: a static uniform grid over the arena listing, per cell, the obstacles (capsules)
// that come within a given reach of any point of the cell. Built once per world; the world
// keeps one for sensing (reach: sensor range + radius) and a finer one for contacts.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

struct Capsule {
  Vec2 a;
  Vec2 b;
  double half_width = 0.0;
};

class CapsuleGrid {
 public:
  // REQUIRES: cell_size > 0.
  void Build(const std::vector<Capsule>& capsules, double width, double height, double cell_size,
             double reach);

  // Indices of the capsules that may lie within reach of p (p outside the arena is clamped).
  const std::vector<std::uint32_t>& Near(Vec2 p) const {
    return cells_[static_cast<std::size_t>(CellY(p.y) * layout_.nx + CellX(p.x))];
  }

 private:
  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }

  GridLayout layout_;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace medea
