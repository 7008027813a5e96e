#include "engine/spatial_grid.h"

#include <bit>

#include "common/check.h"

namespace medea {

namespace {

// One bucket per cell up to this many cells per robot (and this many in any case): with so few
// cells their heads cost less than the robots' arrays. Past it, hashed buckets, at least this
// many per robot, so that a bucket seldom holds another cell's robot. Cells of two diameters at
// the shipped density are tens per robot, so every shipped arena is hashed: its memory follows
// the robots, and the contact tests measured as fast (docs/performance.md, "Memory per robot").
constexpr std::uint64_t kCellsPerRobotUnhashed = 8;
constexpr std::uint64_t kCellsUnhashed = 1024;
constexpr std::uint64_t kBucketsPerRobot = 4;
constexpr std::uint64_t kGoldenRatio64 = 0x9E3779B97F4A7C15;  // 2^64 / golden ratio, odd

}  // namespace

void SpatialGrid::Reset(double width, double height, double cell_size, std::uint32_t robot_count) {
  MEDEA_CHECK(cell_size > 0);
  layout_ = GridLayout::Cover(width, height, cell_size);
  const std::uint64_t cells = layout_.CellCount();
  if (cells > kCellsPerRobotUnhashed * robot_count + kCellsUnhashed) {
    // At least 2 (a shift below 64), and fewer than the cells.
    const std::uint64_t buckets = std::bit_ceil(kBucketsPerRobot * robot_count + 2);
    bucket_multiplier_ = kGoldenRatio64;
    bucket_shift_ = 64 - std::countr_zero(buckets);
    head_.assign(buckets, kNone);
  } else {
    bucket_multiplier_ = 1;
    bucket_shift_ = 0;
    head_.assign(cells, kNone);
  }
  next_.assign(robot_count, kNone);
  prev_.assign(robot_count, kNone);
  bucket_of_robot_.assign(robot_count, kNoBucket);
  position_.assign(robot_count, Vec2{});
}

std::size_t SpatialGrid::bytes() const {
  return (head_.capacity() + next_.capacity() + prev_.capacity()) * sizeof(RobotId) +
         bucket_of_robot_.capacity() * sizeof(std::uint32_t) + position_.capacity() * sizeof(Vec2);
}

void SpatialGrid::Insert(RobotId robot, Vec2 p) {
  MEDEA_CHECK(bucket_of_robot_[robot] == kNoBucket);
  position_[robot] = p;
  Link(robot, BucketOf(p));
}

void SpatialGrid::Move(RobotId robot, Vec2 p) {
  const std::uint32_t old_bucket = bucket_of_robot_[robot];
  MEDEA_CHECK(old_bucket != kNoBucket);
  position_[robot] = p;
  const std::uint32_t bucket = BucketOf(p);
  if (bucket == old_bucket) return;
  Unlink(robot);
  Link(robot, bucket);
}

void SpatialGrid::Link(RobotId robot, std::uint32_t bucket) {
  const RobotId first = head_[bucket];
  next_[robot] = first;
  prev_[robot] = kNone;
  if (first != kNone) prev_[first] = robot;
  head_[bucket] = robot;
  bucket_of_robot_[robot] = bucket;
}

void SpatialGrid::Unlink(RobotId robot) {
  const RobotId before = prev_[robot];
  const RobotId after = next_[robot];
  if (before == kNone) {
    head_[bucket_of_robot_[robot]] = after;
  } else {
    next_[before] = after;
  }
  if (after != kNone) prev_[after] = before;
  bucket_of_robot_[robot] = kNoBucket;
}

}  // namespace medea
