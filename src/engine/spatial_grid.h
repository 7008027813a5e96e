// A uniform grid of the robots' current positions, kept up to date move by move, for the
// contact tests of motion (the still-world queries of sensing and broadcast read the
// NeighbourSnapshot instead).
//
// Layout: each cell is the head of an intrusive doubly linked list through per-robot arrays,
// and the positions live in one per-robot array. A contact query touches about four cells,
// most of them empty: with one 4-byte head per cell the heads of a 1024 x 530 arena take 22 KB
// and the robot arrays a few KB, so a query rarely misses the cache. (A vector per cell spread
// the entries over the heap and the 24-byte cell headers over 130 KB: the loads of the cell
// headers and entries were most of the cost of a move.)
//
// Determinism: the order of robots inside a cell depends on the history of moves, so no query
// may let that order affect its answer. The one query here is an any-overlap test.
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

class SpatialGrid {
 public:
  // REQUIRES: cell_size > 0.
  void Reset(double width, double height, double cell_size, std::uint32_t robot_count);

  void Insert(RobotId robot, Vec2 p);  // REQUIRES: robot is not in the grid
  void Move(RobotId robot, Vec2 p);    // REQUIRES: robot was inserted

  // True if a robot other than self has its centre closer than `distance` to p (strictly:
  // touching is allowed).
  bool AnyOtherWithin(Vec2 p, double distance, RobotId self) const {
    const double limit = distance * distance;
    const int x0 = CellX(p.x - distance), x1 = CellX(p.x + distance);
    const int y0 = CellY(p.y - distance), y1 = CellY(p.y + distance);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (RobotId r = head_[static_cast<std::size_t>(cy * layout_.nx + cx)]; r != kNone;
             r = next_[r]) {
          if (r != self && LengthSquared(position_[r] - p) < limit) return true;
        }
      }
    }
    return false;
  }

 private:
  static constexpr RobotId kNone = ~RobotId{0};
  static constexpr std::uint32_t kNoCell = ~std::uint32_t{0};

  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }
  std::uint32_t CellOf(Vec2 p) const {
    return static_cast<std::uint32_t>(CellY(p.y) * layout_.nx + CellX(p.x));
  }
  void Link(RobotId robot, std::uint32_t cell);
  void Unlink(RobotId robot);

  GridLayout layout_;
  std::vector<RobotId> head_;  // per cell: a robot in it, or kNone
  // Per robot: its neighbours in its cell's list (kNone at the ends), its cell (kNoCell while
  // not inserted) and its position.
  std::vector<RobotId> next_;
  std::vector<RobotId> prev_;
  std::vector<std::uint32_t> cell_of_robot_;
  std::vector<Vec2> position_;
};

}  // namespace medea
