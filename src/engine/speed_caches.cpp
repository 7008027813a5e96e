#include "engine/speed_caches.h"

#include <algorithm>

namespace medea {

void SpeedCaches::Configure(const World& world) {
  const ScenarioSpec& spec = world.spec();
  const std::uint32_t n = spec.robot_count;
  const double r = world.robot_radius();
  robot_count_ = n;
  width_ = spec.width;
  height_ = spec.height;
  // The live grid answers only contact queries (reach: a diameter) during moves: cells of two
  // diameters hold few robots even in a packed cluster, and a query visits at most 2 x 2 cells.
  const double min_cell = MinGridCell(spec.width, spec.height);
  grid_cell_ = std::max(4 * r, min_cell);
  grid_.Reset(width_, height_, grid_cell_, n);
  grid_behind_.assign(n, 0);
  grid_behind_robots_.clear();
  grid_behind_robots_.reserve(n);
  // Snapshot cells of one sensor reach: a sensing query (the square of half-side reach) covers
  // 2 or 3 rows of 2 or 3 cells. Each row costs a few operations and the vector filter is cheap
  // per candidate, so larger cells cost little and smaller ones add rows to every query
  // (docs/performance.md, "Snapshot cell size").
  const double reach = spec.sensor_range + 2 * r;
  snapshot_.Configure(spec.width, spec.height, std::max({reach, 2 * r, min_cell}), n);
  snapshot_stale_ = true;
  fuse_sensing_with_radio_ =
      spec.radio_radius <= reach &&
      std::find(spec.inputs.begin(), spec.inputs.end(), InputGroup::kProximity) != spec.inputs.end();
  proximity_.assign(std::size_t{n} * kProximityRays, 1.0);
  proximity_version_.assign(n, kNoVersion);
  const double nearby_radius = 2 * r + 2 * spec.v_max;
  nearby_radius_ = nearby_radius <= reach ? nearby_radius : 0.0;
  nearby_ids_.assign(nearby_radius_ > 0 ? std::size_t{n} * NearbyRobots::kRoom : 0, 0);
  nearby_count_.assign(n, 0);
  nearby_version_.assign(n, kNoVersion);
  broadcast_filter_.Configure(n);
}

void SpeedCaches::Rebuild(const std::vector<Vec2>& positions) {
  RebuildGrid(positions);
  snapshot_stale_ = true;
  std::fill(proximity_version_.begin(), proximity_version_.end(), kNoVersion);
  std::fill(nearby_version_.begin(), nearby_version_.end(), kNoVersion);
  broadcast_filter_.Reset();
}

void SpeedCaches::Reorder(std::span<const std::uint32_t> from, const RowPermutation& rows,
                          const std::vector<Vec2>& positions) {
  std::vector<std::uint32_t> row_now(from.size());
  for (std::uint32_t s = 0; s < from.size(); ++s) row_now[from[s]] = s;
  rows.Apply(&proximity_, kProximityRays);
  rows.Apply(&proximity_version_);
  rows.Apply(&nearby_ids_, NearbyRobots::kRoom);
  rows.Apply(&nearby_count_);
  rows.Apply(&nearby_version_);
  if (has_nearby_lists()) RenameNearbyRows(row_now);
  broadcast_filter_.Reorder(rows, row_now);
  RebuildGrid(positions);
  if (!snapshot_stale_) snapshot_.Rebuild(positions);
}

void SpeedCaches::RenameNearbyRows(std::span<const std::uint32_t> row_now) {
  for (std::uint32_t r = 0; r < robot_count_; ++r) {
    RobotId* ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
    const std::uint32_t count = std::min(nearby_count_[r], NearbyRobots::kCapacity);
    for (std::uint32_t i = 0; i < count; ++i) ids[i] = row_now[ids[i]];
  }
}

void SpeedCaches::RebuildGrid(const std::vector<Vec2>& positions) {
  grid_.Reset(width_, height_, grid_cell_, robot_count_);
  for (RobotId r = 0; r < positions.size(); ++r) grid_.Insert(r, positions[r]);
  std::fill(grid_behind_.begin(), grid_behind_.end(), 0);
  grid_behind_robots_.clear();
}

const SpatialGrid& SpeedCaches::LiveGrid(const std::vector<Vec2>& positions) {
  for (const RobotId r : grid_behind_robots_) {
    grid_.Move(r, positions[r]);
    grid_behind_[r] = 0;
  }
  grid_behind_robots_.clear();
  return grid_;
}

void SpeedCaches::RefreshSnapshot(const std::vector<Vec2>& positions) {
  if (!snapshot_stale_) return;
  snapshot_.Rebuild(positions);
  snapshot_stale_ = false;
  ++snapshot_version_;
}

const NearbyRobots* SpeedCaches::UsableNearby(RobotId r, NearbyRobots* storage) {
  // The list holds the robots near r in the snapshot of this step's start: r has not moved
  // since (each robot moves once a step) and no other robot has moved more than v_max.
  if (nearby_radius_ == 0 || nearby_version_[r] != snapshot_version_ ||
      nearby_count_[r] > NearbyRobots::kCapacity) {
    return nullptr;
  }
  storage->radius = nearby_radius_;
  storage->ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
  storage->count = nearby_count_[r];
  return storage;
}

std::size_t SpeedCaches::proximity_bytes() const {
  return proximity_.capacity() * sizeof(double) +
         proximity_version_.capacity() * sizeof(std::uint64_t);
}

std::size_t SpeedCaches::nearby_bytes() const {
  return nearby_ids_.capacity() * sizeof(RobotId) +
         nearby_count_.capacity() * sizeof(std::uint32_t) +
         nearby_version_.capacity() * sizeof(std::uint64_t);
}

}  // namespace medea
