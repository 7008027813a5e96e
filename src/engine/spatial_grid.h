// A uniform grid of the robots' positions, for the contact tests of placement and motion
// (SpeedCaches::LiveGrid brings it up to date with the moves before each test; the still-world
// queries of sensing and broadcast read the NeighbourSnapshot instead).
//
// Layout: each bucket is the head of an intrusive doubly linked list through per-robot arrays,
// and the positions live in one per-robot array. A contact query touches about four cells,
// most of them empty, and the heads and robot arrays take a few bytes per robot, so a query
// rarely misses the cache. (A vector per cell spread the entries over the heap and the 24-byte
// cell headers over 130 KB: the loads of the cell headers and entries were most of the cost of
// a move.)
//
// Unless the arena has few cells for its robots, cells share the list heads: a hash of the
// cell's index picks one of a power of two of buckets, a few per robot, so that memory and
// Reset follow the robots, not the arena. A query then also walks the robots of the other cells
// in the buckets it visits, which its distance test rejects. With few cells, each has its own
// bucket (the hash is the identity).
//
// Determinism: the order of robots inside a bucket depends on the history of moves, and which
// cells share one on the arena, so no query may let either affect its answer. The one query
// here is an any-overlap test.
#pragma once

#include <cstddef>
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
  // Whether cells share hashed buckets (for tests; answers do not depend on it).
  bool hashed() const { return bucket_shift_ != 0; }
  // Heap bytes held, counting capacity.
  std::size_t bytes() const;

  // True if a robot other than self has its centre closer than `distance` to p (strictly:
  // touching is allowed).
  bool AnyOtherWithin(Vec2 p, double distance, RobotId self) const {
    const double limit = distance * distance;
    const int x0 = CellX(p.x - distance), x1 = CellX(p.x + distance);
    const int y0 = CellY(p.y - distance), y1 = CellY(p.y + distance);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        for (RobotId r = head_[Bucket(cx, cy)]; r != kNone; r = next_[r]) {
          if (r != self && LengthSquared(position_[r] - p) < limit) return true;
        }
      }
    }
    return false;
  }

 private:
  static constexpr RobotId kNone = ~RobotId{0};
  static constexpr std::uint32_t kNoBucket = ~std::uint32_t{0};

  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }
  // The cell's row-major index times bucket_multiplier_, top bits: Fibonacci hashing when
  // hashed, the index itself otherwise (multiplier 1, shift 0), without a branch.
  std::uint32_t Bucket(int cx, int cy) const {
    const std::uint64_t cell = std::uint64_t(static_cast<std::uint32_t>(cy)) *
                                   static_cast<std::uint32_t>(layout_.nx) +
                               static_cast<std::uint32_t>(cx);
    return static_cast<std::uint32_t>((cell * bucket_multiplier_) >> bucket_shift_);
  }
  std::uint32_t BucketOf(Vec2 p) const { return Bucket(CellX(p.x), CellY(p.y)); }
  void Link(RobotId robot, std::uint32_t bucket);
  void Unlink(RobotId robot);

  GridLayout layout_;
  std::uint64_t bucket_multiplier_ = 1;
  int bucket_shift_ = 0;
  std::vector<RobotId> head_;  // per bucket: a robot in it, or kNone
  // Per robot: its neighbours in its bucket's list (kNone at the ends), its bucket (kNoBucket
  // while not inserted) and its position.
  std::vector<RobotId> next_;
  std::vector<RobotId> prev_;
  std::vector<std::uint32_t> bucket_of_robot_;
  std::vector<Vec2> position_;
};

}  // namespace medea
