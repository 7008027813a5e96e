// CapsuleGrid: a static uniform grid over the arena listing, per cell, the obstacles (capsules)
// that come within a given reach of any point of the cell. Built once per world; the world
// keeps one for sensing (reach: sensor range + radius) and a finer one for contacts.
//
// Layout: the cells' lists packed into one array, with each cell's start (4 bytes a cell, so a
// large arena's grid costs little), and a single cell when there are no capsules at all.
#pragma once

#include <cstdint>
#include <span>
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
  std::span<const std::uint32_t> Near(Vec2 p) const {
    const std::size_t cell = static_cast<std::size_t>(CellY(p.y)) * static_cast<std::size_t>(layout_.nx) +
                             static_cast<std::size_t>(CellX(p.x));
    return {indices_.data() + cell_start_[cell], cell_start_[cell + 1] - cell_start_[cell]};
  }

 private:
  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }

  GridLayout layout_;
  std::vector<std::uint32_t> cell_start_;  // nx * ny + 1 offsets into indices_
  std::vector<std::uint32_t> indices_;
};

}  // namespace medea
