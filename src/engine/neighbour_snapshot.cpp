#include "engine/neighbour_snapshot.h"

#include <algorithm>

#include "common/check.h"

namespace medea {

void NeighbourSnapshot::Configure(double width, double height, double cell_size,
                                  std::uint32_t robot_count) {
  MEDEA_CHECK(cell_size > 0);
  layout_ = GridLayout::Cover(width, height, cell_size);
  cell_start_.assign(layout_.CellCount() + 1, 0);
  cell_of_.assign(robot_count, 0);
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
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t r = 0; r < positions.size(); ++r) {
    const auto cell = static_cast<std::uint32_t>(CellY(positions[r].y) * layout_.nx + CellX(positions[r].x));
    cell_of_[r] = cell;
    ++cell_start_[cell + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // Stable placement in robot id order; cell_start_ is restored afterwards.
  for (std::size_t r = 0; r < positions.size(); ++r) {
    const std::uint32_t slot = cell_start_[cell_of_[r]]++;
    xs_[slot] = positions[r].x;
    ys_[slot] = positions[r].y;
    ids_[slot] = static_cast<RobotId>(r);
    slot_of_[r] = slot;
    fxs_[slot] = static_cast<float>(positions[r].x);
    fys_[slot] = static_cast<float>(positions[r].y);
  }
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

}  // namespace medea
