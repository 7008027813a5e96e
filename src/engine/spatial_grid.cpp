#include "engine/spatial_grid.h"

#include "common/check.h"

namespace medea {

void SpatialGrid::Reset(double width, double height, double cell_size, std::uint32_t robot_count) {
  MEDEA_CHECK(cell_size > 0);
  layout_ = GridLayout::Cover(width, height, cell_size);
  head_.assign(layout_.CellCount(), kNone);
  next_.assign(robot_count, kNone);
  prev_.assign(robot_count, kNone);
  cell_of_robot_.assign(robot_count, kNoCell);
  position_.assign(robot_count, Vec2{});
}

void SpatialGrid::Insert(RobotId robot, Vec2 p) {
  MEDEA_CHECK(cell_of_robot_[robot] == kNoCell);
  position_[robot] = p;
  Link(robot, CellOf(p));
}

void SpatialGrid::Move(RobotId robot, Vec2 p) {
  const std::uint32_t old_cell = cell_of_robot_[robot];
  MEDEA_CHECK(old_cell != kNoCell);
  position_[robot] = p;
  const std::uint32_t cell = CellOf(p);
  if (cell == old_cell) return;
  Unlink(robot);
  Link(robot, cell);
}

void SpatialGrid::Link(RobotId robot, std::uint32_t cell) {
  const RobotId first = head_[cell];
  next_[robot] = first;
  prev_[robot] = kNone;
  if (first != kNone) prev_[first] = robot;
  head_[cell] = robot;
  cell_of_robot_[robot] = cell;
}

void SpatialGrid::Unlink(RobotId robot) {
  const RobotId before = prev_[robot];
  const RobotId after = next_[robot];
  if (before == kNone) {
    head_[cell_of_robot_[robot]] = after;
  } else {
    next_[before] = after;
  }
  if (after != kNone) prev_[after] = before;
  cell_of_robot_[robot] = kNoCell;
}

}  // namespace medea
