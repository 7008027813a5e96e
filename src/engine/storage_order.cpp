#include "engine/storage_order.h"

#include "common/check.h"

namespace medea {

void StorageOrder::Reset(std::uint32_t robot_count) {
  count_ = robot_count;
  identity_ = true;
  std::vector<RobotId>().swap(id_of_);
  std::vector<std::uint32_t>().swap(row_of_);
}

void StorageOrder::Reorder(std::span<const std::uint32_t> from) {
  MEDEA_CHECK(from.size() == count_);
  std::vector<RobotId> ids(count_);
  bool identity = true;
  for (std::uint32_t row = 0; row < count_; ++row) {
    MEDEA_CHECK(from[row] < count_);
    ids[row] = id_of(from[row]);
    identity = identity && ids[row] == row;
  }
  if (identity) {
    Reset(count_);
    return;
  }
  row_of_.assign(count_, count_);
  for (std::uint32_t row = 0; row < count_; ++row) {
    MEDEA_CHECK(row_of_[ids[row]] == count_);  // each robot once
    row_of_[ids[row]] = row;
  }
  id_of_ = std::move(ids);
  identity_ = false;
}

std::vector<std::uint32_t> StorageOrder::ToIdentity() const {
  std::vector<std::uint32_t> from(count_);
  for (RobotId id = 0; id < count_; ++id) from[id] = row_of(id);
  return from;
}

RowPermutation::RowPermutation(std::span<const std::uint32_t> from) {
  const auto count = static_cast<std::uint32_t>(from.size());
  std::vector<std::uint8_t> seen(count, 0);
  for (std::uint32_t start = 0; start < count; ++start) {
    if (seen[start] || from[start] == start) continue;
    for (std::uint32_t t = start; !seen[t]; t = from[t]) {
      MEDEA_CHECK(from[t] < count);
      seen[t] = 1;
      cycles_.push_back(t);
    }
    MEDEA_CHECK(cycles_.back() != start && from[cycles_.back()] == start);  // a whole cycle
    ends_.push_back(static_cast<std::uint32_t>(cycles_.size()));
  }
}

}  // namespace medea
