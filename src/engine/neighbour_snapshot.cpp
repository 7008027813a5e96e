#include "engine/neighbour_snapshot.h"

#include <algorithm>

#include "common/check.h"

namespace medea {

namespace {

// The dense table's rebuild costs a few passes over its cells, the sparse index's queries a
// binary search per row end: a table of up to this many cells per robot (and this many in any
// case, 16 KB) costs less than the searches (docs/performance.md, "Sparse arenas").
constexpr std::uint64_t kDenseCellsPerRobot = 16;
constexpr std::uint64_t kDenseCellsAlways = 4096;

// Sorts distinct keys in time linear in their count plus the moves insertion needs, as long as
// those stay few (a nearly sorted array); past a budget of moves, by std::sort instead, so that
// any order costs O(n log n) at most. Distinct keys have one sorted order, whichever sort runs.
void SortNearlySorted(std::vector<std::uint64_t>& keys) {
  std::size_t budget = 4 * keys.size() + 64;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const std::uint64_t key = keys[i];
    std::size_t j = i;
    for (; j > 0 && keys[j - 1] > key; --j) {
      if (budget-- == 0) {
        keys[j] = key;  // the array holds every key again before the fallback
        std::sort(keys.begin(), keys.end());
        return;
      }
      keys[j] = keys[j - 1];
    }
    keys[j] = key;
  }
}

}  // namespace

void NeighbourSnapshot::Configure(double width, double height, double cell_size,
                                  std::uint32_t robot_count) {
  MEDEA_CHECK(cell_size > 0);
  layout_ = GridLayout::Cover(width, height, cell_size);
  sparse_ = layout_.CellCount() > kDenseCellsPerRobot * robot_count + kDenseCellsAlways;
  if (sparse_) {
    std::vector<std::uint32_t>().swap(cell_start_);
    std::vector<std::uint32_t>().swap(cell_of_);
    slot_key_.assign(robot_count, 0);
    order_.resize(robot_count);
    for (std::uint32_t r = 0; r < robot_count; ++r) order_[r] = r;  // cell 0, robot r
  } else {
    cell_start_.assign(layout_.CellCount() + 1, 0);
    cell_of_.assign(robot_count, 0);
    std::vector<std::uint32_t>().swap(slot_key_);
    std::vector<std::uint64_t>().swap(order_);
  }
  xs_.assign(robot_count, 0.0);
  ys_.assign(robot_count, 0.0);
  ids_.assign(robot_count + kPadding, 0);
  slot_of_.assign(robot_count, 0);
  // Far enough to fail any reach test, small enough that its square stays finite in float.
  fxs_.assign(robot_count + kPadding, 1e18f);
  fys_.assign(robot_count + kPadding, 1e18f);
}

void NeighbourSnapshot::Rebuild(const std::vector<Vec2>& positions) {
  MEDEA_CHECK(positions.size() + kPadding == ids_.size());
  if (sparse_) {
    RebuildSparse(positions);
  } else {
    RebuildDense(positions);
  }
}

void NeighbourSnapshot::Place(std::uint32_t slot, RobotId r, Vec2 p) {
  xs_[slot] = p.x;
  ys_[slot] = p.y;
  ids_[slot] = r;
  slot_of_[r] = slot;
  fxs_[slot] = static_cast<float>(p.x);
  fys_[slot] = static_cast<float>(p.y);
}

void NeighbourSnapshot::RebuildDense(const std::vector<Vec2>& positions) {
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t r = 0; r < positions.size(); ++r) {
    const std::uint32_t cell = CellKey(CellX(positions[r].x), CellY(positions[r].y));
    cell_of_[r] = cell;
    ++cell_start_[cell + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // Stable placement in row order; cell_start_ is restored afterwards. One array at a
  // time: the writes land anywhere in the array, and in a large swarm the arrays together are
  // larger than the core's own cache while each alone fits (the passes themselves read only
  // slot_of_ and the positions, front to back).
  const std::size_t n = positions.size();
  for (std::size_t r = 0; r < n; ++r) {
    const std::uint32_t slot = cell_start_[cell_of_[r]]++;
    slot_of_[r] = slot;
    ids_[slot] = static_cast<RobotId>(r);
  }
  for (std::size_t r = 0; r < n; ++r) xs_[slot_of_[r]] = positions[r].x;
  for (std::size_t r = 0; r < n; ++r) ys_[slot_of_[r]] = positions[r].y;
  for (std::size_t r = 0; r < n; ++r) fxs_[slot_of_[r]] = static_cast<float>(positions[r].x);
  for (std::size_t r = 0; r < n; ++r) fys_[slot_of_[r]] = static_cast<float>(positions[r].y);
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

void NeighbourSnapshot::RebuildSparse(const std::vector<Vec2>& positions) {
  // The new keys in the last rebuild's order, then sorted: by cell, and by robot id within one.
  for (std::uint64_t& entry : order_) {
    const auto r = static_cast<RobotId>(entry);
    const std::uint32_t cell = CellKey(CellX(positions[r].x), CellY(positions[r].y));
    entry = (std::uint64_t{cell} << 32) | r;
  }
  SortNearlySorted(order_);
  for (std::uint32_t slot = 0; slot < order_.size(); ++slot) {
    const auto r = static_cast<RobotId>(order_[slot]);
    slot_key_[slot] = static_cast<std::uint32_t>(order_[slot] >> 32);
    Place(slot, r, positions[r]);
  }
}

}  // namespace medea
