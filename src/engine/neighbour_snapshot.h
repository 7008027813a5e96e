// NeighbourSnapshot: robot positions copied into one array sorted by grid cell, rebuilt when
// robots have moved, for the queries that read a still world (sensing, broadcast).
//
// Sorting by cell index (row-major) makes the cells of one grid row contiguous, so a query is a
// few linear scans over packed x and y arrays instead of a walk through per-cell lists and
// scattered robot records. Rebuilding is a counting sort, O(robots + cells). The order within a
// cell is by robot id, so the snapshot is a pure function of the positions; callers still use
// results order-independently.
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"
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
  // run per grid row of the square of half-side radius around p. (Clipping each row to the
  // circle's extent would shorten the runs a little, but its per-row square root and branches
  // cost more than the filter spends on the extra candidates.)
  template <typename Visit>
  void ForEachRunAround(Vec2 p, double radius, Visit&& visit) const {
    const int y0 = CellY(p.y - radius), y1 = CellY(p.y + radius);
    const int x0 = CellX(p.x - radius), x1 = CellX(p.x + radius);
    for (int cy = y0; cy <= y1; ++cy) {
      const std::uint32_t begin = cell_start_[static_cast<std::size_t>(cy * layout_.nx + x0)];
      const std::uint32_t end = cell_start_[static_cast<std::size_t>(cy * layout_.nx + x1 + 1)];
      if (begin < end) visit(begin, end);
    }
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

 private:
  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }

  GridLayout layout_;
  std::vector<std::uint32_t> cell_start_;  // nx * ny + 1 offsets
  std::vector<std::uint32_t> cell_of_;     // per robot, scratch
  std::vector<double> xs_;
  std::vector<double> ys_;
  std::vector<RobotId> ids_;
  std::vector<std::uint32_t> slot_of_;
  std::vector<float> fxs_;
  std::vector<float> fys_;
};

}  // namespace medea
