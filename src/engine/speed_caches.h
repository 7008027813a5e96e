// SpeedCaches: everything the engine derives from the model state (engine/model_state.h) only
// to go faster. Nothing in here is state: each cache is a pure function of the state, so a
// simulation that drops them all (Reset) and rebuilds them from its ModelState takes the same
// decisions, bit for bit. A snapshot therefore writes the ModelState and none of this.
//
// The caches, and what each is derived from:
//  - the live grid: the robots' current positions (for contact tests during moves);
//  - the neighbour snapshot: the positions as of its last rebuild, stale once a robot moves;
//  - each robot's proximity reading, sensed in its broadcast's pass (valid for one snapshot);
//  - each robot's nearby list, the robots its next move can touch (valid for one snapshot);
//  - the broadcast filter: the receivers each sender's broadcast cannot change (from the lists).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "engine/broadcast_filter.h"
#include "engine/neighbour_snapshot.h"
#include "engine/prefetch_line.h"
#include "engine/sensors.h"
#include "engine/spatial_grid.h"
#include "engine/storage_order.h"
#include "engine/world.h"
#include "geometry/vec2.h"

namespace medea {

class SpeedCaches {
 public:
  // Sizes every cache for the world's robots and decides which ones the scenario can use.
  void Configure(const World& world);
  // Drops what was derived and rebuilds it from the state: the grid from the positions. The
  // snapshot is stale after it.
  void Rebuild(const std::vector<Vec2>& positions);
  // The rows moved (RobotTable::Reorder: row s holds what row from[s] held) and no robot did, so
  // what was derived still holds: the readings, the nearby lists and the filter's records move
  // with their rows, with the rows they name renamed, and the grid and the snapshot are rebuilt
  // from the same positions (the snapshot keeps its version: its readings stay valid). A sort of
  // a large swarm's rows then costs no sensing pass and no filter's worth of list reads.
  void Reorder(std::span<const std::uint32_t> from, const RowPermutation& rows,
               const std::vector<Vec2>& positions);

  // --- Positions. The live grid holds the robots' current positions, for the contact tests of
  // placement and of the moves without a nearby list. A move only records its robot
  // (RobotMoved), and LiveGrid applies the recorded moves before it answers: a swarm whose
  // moves all have lists spends nothing on the grid, and one that needs it spends at most one
  // grid update per move, as updating it at every move would. (The grid's answers depend on the
  // positions alone, not on the order it learnt them in: spatial_grid.h.)
  const SpatialGrid& LiveGrid(const std::vector<Vec2>& positions);
  // REQUIRES: r is not in the grid yet.
  void PlaceInGrid(RobotId r, Vec2 p) { grid_.Insert(r, p); }
  // r's move is done (whether it moved or was blocked): the snapshot is stale, and if r moved,
  // the grid is behind.
  void RobotMoved(RobotId r, bool moved) {
    snapshot_stale_ = true;
    if (moved && !grid_behind_[r]) {
      grid_behind_[r] = 1;
      grid_behind_robots_.push_back(r);
    }
  }
  // Rebuilds the snapshot if a robot moved since the last rebuild.
  void RefreshSnapshot(const std::vector<Vec2>& positions);
  const NeighbourSnapshot& snapshot() const { return snapshot_; }

  // --- Proximity readings sensed by a broadcast for the sender's next step.
  // Whether a broadcast senses too: the scenario has proximity inputs and the radio circle lies
  // within sensor reach, so one query can serve both.
  bool fuse_sensing_with_radio() const { return fuse_sensing_with_radio_; }
  // r's reading from the current snapshot, or null if it has none.
  const double* ProximityReading(RobotId r) const {
    return proximity_version_[r] == snapshot_version_
               ? proximity_.data() + std::size_t{r} * kProximityRays
               : nullptr;
  }
  // Where to sense r's reading; it is valid for the current snapshot once written.
  double* ProximitySlot(RobotId r) {
    proximity_version_[r] = snapshot_version_;
    return proximity_.data() + std::size_t{r} * kProximityRays;
  }

  // --- Nearby lists: a robot moves at most v_max a step, so robots further than 2 radii +
  // 2 v_max apart in the snapshot cannot meet before it is rebuilt.
  bool has_nearby_lists() const { return nearby_radius_ > 0; }
  // Storage for r's list, filled by the sensing pass; call NearbyFilled after it.
  NearbyRobots NearbySlot(RobotId r) {
    NearbyRobots nearby;
    nearby.radius = nearby_radius_;
    nearby.ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
    return nearby;
  }
  void NearbyFilled(RobotId r, std::uint32_t count) {
    nearby_count_[r] = count;
    nearby_version_[r] = snapshot_version_;
  }
  // Asks the memory for what sensing r writes: its reading and its nearby list.
  void PrefetchSensingSlots(RobotId r) const {
    PrefetchLine(proximity_.data() + std::size_t{r} * kProximityRays);
    PrefetchLine(&proximity_version_[r]);
    PrefetchNearby(r);
  }
  // Asks the memory for r's list, for UsableNearby soon after.
  void PrefetchNearby(RobotId r) const {
    PrefetchLine(&nearby_version_[r]);
    PrefetchLine(&nearby_count_[r]);
    if (nearby_radius_ > 0) {
      const RobotId* ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
      PrefetchLine(ids);
      PrefetchLine(ids + 16);
    }
  }
  // Asks the memory for the positions of the robots in r's list, once the list itself has
  // arrived (PrefetchNearby some time before), when the list can be used now.
  void PrefetchNearbyPositions(RobotId r, const std::vector<Vec2>& positions) const {
    if (nearby_radius_ == 0 || nearby_version_[r] != snapshot_version_) return;
    const std::uint32_t count = std::min(nearby_count_[r], NearbyRobots::kCapacity);
    const RobotId* ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
    for (std::uint32_t i = 0; i < count; ++i) PrefetchLine(&positions[ids[i]]);
  }
  // r's list, or null when it cannot be used now (none, from an older snapshot, or overflowed).
  const NearbyRobots* UsableNearby(RobotId r, NearbyRobots* storage);

  // --- The broadcast filter (engine/broadcast_filter.h).
  BroadcastFilter& broadcast_filter() { return broadcast_filter_; }
  const BroadcastFilter& broadcast_filter() const { return broadcast_filter_; }

  // Heap bytes of the per-robot caches, counting capacity (the grid and the snapshot are not
  // counted here).
  std::size_t proximity_bytes() const;
  std::size_t nearby_bytes() const;

 private:
  void RebuildGrid(const std::vector<Vec2>& positions);  // from the positions, none behind
  // The rows named in the nearby lists become row_now[row] (Reorder).
  void RenameNearbyRows(std::span<const std::uint32_t> row_now);

  static constexpr std::uint64_t kNoVersion = ~std::uint64_t{0};  // never a snapshot's version

  std::uint32_t robot_count_ = 0;
  double width_ = 0, height_ = 0, grid_cell_ = 0;
  SpatialGrid grid_;
  std::vector<std::uint8_t> grid_behind_;   // per robot: moved since the grid learnt its position
  std::vector<RobotId> grid_behind_robots_;  // those robots
  NeighbourSnapshot snapshot_;
  bool snapshot_stale_ = true;
  std::uint64_t snapshot_version_ = 0;  // rebuilds so far
  bool fuse_sensing_with_radio_ = false;
  std::vector<double> proximity_;  // robot r's reading at [r * kProximityRays ..]
  std::vector<std::uint64_t> proximity_version_;
  double nearby_radius_ = 0;  // 0: no lists (2 v_max beyond sensor reach)
  std::vector<RobotId> nearby_ids_;  // robot r's list at [r * NearbyRobots::kRoom ..]
  std::vector<std::uint32_t> nearby_count_;
  std::vector<std::uint64_t> nearby_version_;
  BroadcastFilter broadcast_filter_;
};

}  // namespace medea
