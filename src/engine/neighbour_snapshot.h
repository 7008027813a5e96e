// NeighbourSnapshot: robot positions copied into one array sorted by grid cell, rebuilt when
// robots have moved, for the queries that read a still world (sensing, broadcast).
//
// Sorting by cell index (row-major) makes the cells of one grid row contiguous, so a query is a
// few linear scans over packed x and y arrays instead of a walk through per-cell lists and
// scattered robot records. The snapshot names robots by their rows (engine/storage_order.h),
// and the order within a cell is by row, so the snapshot, and the runs a query visits, are a
// pure function of the positions in their rows; every query's answer is order-free.
//
// Two indexes find a row's run, chosen once by how many cells the arena has per robot; both
// give the same runs in the same order, so the choice changes no result:
//  - dense: a table of each cell's first slot, rebuilt by a counting sort, O(robots + cells),
//    and read with two loads per row;
//  - sparse (an arena with far more cells than robots, where a pass over every cell would
//    cost more than the robots' work): each slot's cell key, sorted, and a binary search per
//    row end, so that a rebuild costs O(robots) (the order of the last rebuild is nearly
//    sorted: a robot seldom changes cell between two) and a query O(log robots) per row.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "engine/prefetch_line.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

class NeighbourSnapshot {
 public:
  // REQUIRES: cell_size > 0.
  void Configure(double width, double height, double cell_size, std::uint32_t robot_count);
  void Rebuild(const std::vector<Vec2>& positions);

  // Calls visit(begin, end) for index ranges into xs()/ys()/ids() that together hold every
  // robot whose centre lies within `radius` of p (and more: callers filter by distance): one
  // run per non-empty grid row of the square of half-side radius around p, in row order.
  // (Clipping each row to the circle's extent would shorten the runs a little, but its per-row
  // square root and branches cost more than the filter spends on the extra candidates.)
  template <typename Visit>
  void ForEachRunAround(Vec2 p, double radius, Visit&& visit) const {
    const int y0 = CellY(p.y - radius), y1 = CellY(p.y + radius);
    const int x0 = CellX(p.x - radius), x1 = CellX(p.x + radius);
    if (sparse_) {
      ForEachSparseRun(x0, x1, y0, y1, visit);
      return;
    }
    for (int cy = y0; cy <= y1; ++cy) {
      const std::uint32_t begin = cell_start_[CellKey(x0, cy)];
      const std::uint32_t end = cell_start_[CellKey(x1, cy) + 1];
      if (begin < end) visit(begin, end);
    }
  }

  // Asks the memory for what a filter over the runs of ForEachRunAround(p, radius) will read,
  // without changing anything, for a query some robots ahead. It reads the index itself (asking
  // for the index first, some queries earlier still, cost more instructions than it saved).
  void PrefetchRowsAround(Vec2 p, double radius) const {
    ForEachRunAround(p, radius, [this](std::uint32_t begin, std::uint32_t end) {
      PrefetchSlots(begin);
      PrefetchSlots(end - 1);
    });
  }

  // Entries past the last robot, far away: vector loops may read up to kPadding - 1 entries
  // past the end of a run (in the float copies and the ids; the double arrays are not padded,
  // and the AVX-512 kernel reads them with masked loads).
  static constexpr std::size_t kPadding = 8;

  // Single-precision copies of xs() and ys(), for filters that only need to be conservative.
  const float* xs_float() const { return fxs_.data(); }
  const float* ys_float() const { return fys_.data(); }
  const double* xs() const { return xs_.data(); }
  const double* ys() const { return ys_.data(); }
  const RobotId* ids() const { return ids_.data(); }
  // The index of robot r in xs()/ys()/ids().
  std::uint32_t slot_of(RobotId r) const { return slot_of_[r]; }
  // Whether the sparse index is in use (for tests and benchmarks; results do not depend on it).
  bool sparse() const { return sparse_; }

 private:
  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }
  // Row-major; below 2^32, since grids have at most about 4e6 cells (MinGridCell).
  std::uint32_t CellKey(int cx, int cy) const {
    return static_cast<std::uint32_t>(cy) * static_cast<std::uint32_t>(layout_.nx) +
           static_cast<std::uint32_t>(cx);
  }
  void PrefetchSlots(std::uint32_t slot) const {
    PrefetchLine(&fxs_[slot]);
    PrefetchLine(&fys_[slot]);
    PrefetchLine(&xs_[slot]);
    PrefetchLine(&ys_[slot]);
    PrefetchLine(&ids_[slot]);
  }
  void RebuildDense(const std::vector<Vec2>& positions);
  void RebuildSparse(const std::vector<Vec2>& positions);
  void Place(std::uint32_t slot, RobotId r, Vec2 p);

  // The sparse index's runs, found in slot_key_: first the slots of the whole square's key
  // range, then each row's within them (usually a handful of slots, often only the robot's own).
  template <typename Visit>
  void ForEachSparseRun(int x0, int x1, int y0, int y1, Visit& visit) const {
    const std::uint32_t* keys = slot_key_.data();
    const std::uint32_t* lo = std::lower_bound(keys, keys + slot_key_.size(), CellKey(x0, y0));
    const std::uint32_t* hi = std::upper_bound(lo, keys + slot_key_.size(), CellKey(x1, y1));
    for (int cy = y0; cy <= y1 && lo < hi; ++cy) {
      const std::uint32_t* begin = std::lower_bound(lo, hi, CellKey(x0, cy));
      const std::uint32_t* end = std::upper_bound(begin, hi, CellKey(x1, cy));
      if (begin < end) {
        visit(static_cast<std::uint32_t>(begin - keys), static_cast<std::uint32_t>(end - keys));
      }
      lo = end;
    }
  }

  GridLayout layout_;
  bool sparse_ = false;
  std::vector<std::uint32_t> cell_start_;  // dense: nx * ny + 1 offsets
  std::vector<std::uint32_t> cell_of_;     // dense: per robot, scratch
  std::vector<std::uint32_t> slot_key_;    // sparse: per slot, its cell's key (sorted)
  // sparse: per slot, (cell key << 32) | row, in the order of the last rebuild
  std::vector<std::uint64_t> order_;
  std::vector<double> xs_;
  std::vector<double> ys_;
  std::vector<RobotId> ids_;
  std::vector<std::uint32_t> slot_of_;
  std::vector<float> fxs_;
  std::vector<float> fys_;
};

}  // namespace medea
