#include "engine/coverage_map.h"

#include <algorithm>
#include <cmath>

#include "geometry/grid_cell.h"

namespace medea {

void CoverageMap::Configure(double width, double height, std::uint32_t robot_count) {
  nx_ = std::max(1, static_cast<int>(std::ceil(width / kCoverageCell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height / kCoverageCell)));
  words_per_robot_ = (static_cast<std::size_t>(nx_ * ny_) + 63) / 64;
  bits_.assign(words_per_robot_ * robot_count, 0);
  visited_.assign(robot_count, 0);
}

void CoverageMap::Visit(RobotId r, Vec2 p) {
  const int cx = ClampedCell(p.x / kCoverageCell, nx_);
  const int cy = ClampedCell(p.y / kCoverageCell, ny_);
  const std::size_t cell = static_cast<std::size_t>(cy * nx_ + cx);
  std::uint64_t& word = bits_[words_per_robot_ * r + cell / 64];
  const std::uint64_t mask = std::uint64_t{1} << (cell % 64);
  if ((word & mask) == 0) {
    word |= mask;
    ++visited_[r];
  }
}

void CoverageMap::Clear(RobotId r) {
  std::fill_n(bits_.begin() + static_cast<std::ptrdiff_t>(words_per_robot_ * r), words_per_robot_, 0);
  visited_[r] = 0;
}

}  // namespace medea
