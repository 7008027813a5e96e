// A uniform grid of the robots' current positions, kept up to date move by move, for the
// contact tests of motion (the still-world queries of sensing and broadcast read the
// NeighbourSnapshot instead).
//
// Determinism: the order of robots inside a cell depends on the history of moves, so no query
// may let that order affect its answer. The one query here is an any-overlap test.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/ids.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

class SpatialGrid {
 public:
  // REQUIRES: cell_size > 0.
  void Reset(double width, double height, double cell_size, std::uint32_t robot_count);

  void Insert(RobotId robot, Vec2 p);
  void Move(RobotId robot, Vec2 p);  // REQUIRES: robot was inserted

  // True if a robot other than self has its centre closer than `distance` to p (strictly:
  // touching is allowed). Each cell stores positions with the ids, so the test reads no robot
  // records.
  bool AnyOtherWithin(Vec2 p, double distance, RobotId self) const {
    const double limit = distance * distance;
    const int x0 = CellX(p.x - distance), x1 = CellX(p.x + distance);
    const int y0 = CellY(p.y - distance), y1 = CellY(p.y + distance);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (const Entry& e : cells_[static_cast<std::size_t>(cy * layout_.nx + cx)]) {
          if (e.robot != self && LengthSquared(e.position - p) < limit) return true;
        }
      }
    }
    return false;
  }

 private:
  struct Entry {
    Vec2 position;
    RobotId robot;
  };
  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }
  int CellOf(Vec2 p) const { return CellY(p.y) * layout_.nx + CellX(p.x); }

  GridLayout layout_;
  std::vector<std::vector<Entry>> cells_;
  std::vector<int> cell_of_robot_;
};

}  // namespace medea
