#include "engine/spatial_grid.h"

#include <algorithm>

#include "common/check.h"

namespace medea {

void SpatialGrid::Reset(double width, double height, double cell_size, std::uint32_t robot_count) {
  MEDEA_CHECK(cell_size > 0);
  layout_ = GridLayout::Cover(width, height, cell_size);
  cells_.assign(layout_.CellCount(), {});
  cell_of_robot_.assign(robot_count, -1);
}

void SpatialGrid::Insert(RobotId robot, Vec2 p) {
  const int cell = CellOf(p);
  cells_[static_cast<std::size_t>(cell)].push_back({p, robot});
  cell_of_robot_[robot] = cell;
}

void SpatialGrid::Move(RobotId robot, Vec2 p) {
  const int old_cell = cell_of_robot_[robot];
  MEDEA_CHECK(old_cell >= 0);
  const int cell = CellOf(p);
  std::vector<Entry>& from = cells_[static_cast<std::size_t>(old_cell)];
  auto it = std::find_if(from.begin(), from.end(), [robot](const Entry& e) { return e.robot == robot; });
  MEDEA_CHECK(it != from.end());
  if (cell == old_cell) {
    it->position = p;
    return;
  }
  *it = from.back();
  from.pop_back();
  cells_[static_cast<std::size_t>(cell)].push_back({p, robot});
  cell_of_robot_[robot] = cell;
}

}  // namespace medea
