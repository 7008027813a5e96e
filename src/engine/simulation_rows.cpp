// The robots' rows in memory (engine/storage_order.h). In a large swarm, a robot's neighbours
// are anywhere in the columns when rows follow robot ids, so sensing, the broadcasts and the
// moves read a line or a page per neighbour. Sorted by where the robots are, neighbours share
// lines and pages. The robots drift, so the rows are sorted again from time to time; each sort
// costs a pass over every column, the speed caches' included (SpeedCaches::Reorder).
#include <algorithm>

#include "engine/simulation.h"
#include "numeric/random_stream.h"

namespace medea {
namespace {

// Robots are sorted along horizontal bands of this height, left to right in even bands and
// right to left in odd ones, so that the last robot of a band sits near the first of the next.
// A band a few sensor ranges high keeps most of a robot's neighbours within the rows of its own
// band and the next.
constexpr double kBandHeight = 256.0;

}  // namespace

void Simulation::MaybeSortRows(std::size_t stepping) {
  const std::uint32_t n = state_.robots.count;
  if (options_.sort_rows_every == 0 || n < std::max<std::uint32_t>(2, options_.sort_rows_from)) {
    return;
  }
  steps_since_sort_ += stepping;
  if (steps_since_sort_ < std::uint64_t{options_.sort_rows_every} * n) return;
  steps_since_sort_ = 0;
  ReorderRows(options_.shuffle_rows ? RowsShuffled() : RowsInArenaOrder());
}

std::vector<std::uint32_t> Simulation::RowsInArenaOrder() const {
  const RobotTable& robots = state_.robots;
  const double width = world_.spec().width;
  // A key per row: band, then the distance along the band, then the row (which breaks ties and
  // comes back out of the sorted key).
  std::vector<std::uint64_t> keys(robots.count);
  for (std::uint32_t r = 0; r < robots.count; ++r) {
    const Vec2 p = robots.position[r];
    const auto band = static_cast<std::uint64_t>(std::max(0.0, p.y) / kBandHeight);
    const double along = (band & 1) ? width - p.x : p.x;
    const auto x = static_cast<std::uint64_t>(std::clamp(along, 0.0, double{0xFFFFF}));
    keys[r] = (band << 52) | (x << 32) | r;
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> from(robots.count);
  for (std::uint32_t s = 0; s < robots.count; ++s) from[s] = static_cast<std::uint32_t>(keys[s]);
  return from;
}

std::vector<std::uint32_t> Simulation::RowsShuffled() {
  // Its own stream, outside the model: the order it draws decides nothing.
  RandomStream rng(options_.seed, RandomPurpose::kStepOrder, 1 + sorts_++);
  std::vector<std::uint32_t> from(state_.robots.count);
  for (std::uint32_t s = 0; s < from.size(); ++s) from[s] = s;
  for (std::size_t i = from.size(); i > 1; --i) {
    std::swap(from[i - 1], from[static_cast<std::size_t>(rng.Below(i))]);
  }
  return from;
}

void Simulation::ReorderRows(std::span<const std::uint32_t> from) {
  const RowPermutation rows(from);
  state_.robots.Reorder(from, rows);
  state_.one_plus_one.Reorder(rows);
  state_.coverage.Reorder(rows);
  state_.gap.Reorder(rows);
  // The scratch needs no reordering: the rows move only between two times, and what it holds
  // then is either nothing (broadcasting_, moved_alone_) or no longer read (pose_time_).
  caches_.Reorder(from, rows, state_.robots.position);
}

void Simulation::RestoreIdOrder() {
  if (state_.robots.order.identity()) return;
  ReorderRows(state_.robots.order.ToIdentity());
}

void Simulation::RowsOf(const std::vector<ScheduledEvent>& batch,
                        std::vector<std::uint32_t>* rows) const {
  rows->clear();
  const std::uint32_t n = state_.robots.count;
  if (batch.size() == n) {
    for (std::uint32_t r = 0; r < n; ++r) rows->push_back(r);
    return;
  }
  for (const ScheduledEvent& e : batch) rows->push_back(RowOf(e.entity));
}

}  // namespace medea
