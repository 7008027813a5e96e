#include "engine/coverage_map.h"

#include <algorithm>
#include <cmath>

namespace medea {

void CoverageMap::Configure(double width, double height, std::uint32_t robot_count) {
  nx_ = std::max(1, static_cast<int>(std::ceil(width / kCoverageCell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height / kCoverageCell)));
  cells_.clear();
  cells_.reserve(robot_count);
  const auto columns = static_cast<std::uint32_t>(nx_);
  for (std::uint32_t r = 0; r < robot_count; ++r) cells_.emplace_back(columns);
  last_cell_.assign(robot_count, kNoCell);
}

void CoverageMap::Clear(RobotId r) {
  cells_[r].Clear();
  last_cell_[r] = kNoCell;
}

void CoverageMap::Reorder(const RowPermutation& rows) {
  rows.Apply(&cells_);
  rows.Apply(&last_cell_);
}

bool CoverageMap::Restore(RobotId r, std::span<const std::uint64_t> cells) {
  Clear(r);
  const std::uint64_t total = total_cells();
  for (std::uint64_t cell : cells) {
    if (cell >= total || !cells_[r].Insert(cell)) return false;
  }
  return true;  // last_cell_ stays kNoCell: the next Visit then probes the set, all it caches
}

std::size_t CoverageMap::bytes() const {
  std::size_t total =
      cells_.capacity() * sizeof(CellSet) + last_cell_.capacity() * sizeof(std::uint64_t);
  for (const CellSet& set : cells_) total += set.bytes();
  return total;
}

}  // namespace medea
