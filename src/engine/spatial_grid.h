// A uniform grid of robot ids for neighbour queries (sensors, collisions, broadcast).
//
// Determinism: the order of ids inside a cell depends on the history of moves, so no caller may
// let that order affect behaviour. Every query result is used order-independently (a minimum
// distance, an any-overlap test, or a set of receivers each handled on its own).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/ids.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

class SpatialGrid {
 public:
  // REQUIRES: cell_size > 0. Queries with reach <= cell_size visit at most 3 x 3 cells.
  void Reset(double width, double height, double cell_size, std::uint32_t robot_count);

  void Insert(RobotId robot, Vec2 p);
  void Move(RobotId robot, Vec2 p);  // REQUIRES: robot was inserted

  // Calls visit(robot) for every robot in the cells overlapping the square of half-side reach
  // around p (a superset of the robots within reach; callers filter by distance).
  template <typename Visit>
  void ForEachCandidate(Vec2 p, double reach, Visit&& visit) const {
    const int x0 = CellX(p.x - reach), x1 = CellX(p.x + reach);
    const int y0 = CellY(p.y - reach), y1 = CellY(p.y + reach);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (RobotId id : cells_[static_cast<std::size_t>(cy * nx_ + cx)]) visit(id);
      }
    }
  }

 private:
  int CellX(double x) const { return ClampedCell(x * inv_cell_, nx_); }
  int CellY(double y) const { return ClampedCell(y * inv_cell_, ny_); }
  int CellOf(Vec2 p) const { return CellY(p.y) * nx_ + CellX(p.x); }

  double inv_cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::vector<RobotId>> cells_;
  std::vector<int> cell_of_robot_;
};

}  // namespace medea
