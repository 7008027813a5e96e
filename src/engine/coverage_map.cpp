#include "engine/coverage_map.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace medea {

void CoverageMap::Configure(double width, double height, std::uint32_t robot_count) {
  nx_ = std::max(1, static_cast<int>(std::ceil(width / kCoverageCell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height / kCoverageCell)));
  // In 64 bits: the product of two ints overflows on arenas World::Compile accepts.
  words_per_robot_ = (static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 63) / 64;
  bits_.assign(words_per_robot_ * robot_count, 0);
  visited_.assign(robot_count, 0);
  last_cell_.assign(robot_count, kNoCell);
}

void CoverageMap::Clear(RobotId r) {
  std::fill_n(bits_.begin() + static_cast<std::ptrdiff_t>(words_per_robot_ * r), words_per_robot_, 0);
  visited_[r] = 0;
  last_cell_[r] = kNoCell;
}

void CoverageMap::Restore(RobotId r, std::span<const std::uint64_t> words) {
  std::uint32_t visited = 0;
  for (std::size_t i = 0; i < words_per_robot_; ++i) {
    bits_[words_per_robot_ * r + i] = words[i];
    visited += static_cast<std::uint32_t>(std::popcount(words[i]));
  }
  // Each first visit of a cell sets one bit and counts one, so the count is the bits' popcount.
  visited_[r] = visited;
  last_cell_[r] = kNoCell;  // the next Visit then checks the bitmap, which is all it caches
}

}  // namespace medea
