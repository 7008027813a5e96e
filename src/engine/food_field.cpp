#include "engine/food_field.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"

namespace medea {

namespace {

// At most this many cells per item, and this many in any case (16 KB of cell offsets): past
// them the cells grow, so that few items in a vast arena do not take a table over all of it.
constexpr double kCellsPerItem = 16;
constexpr double kCellsAlways = 4096;

}  // namespace

void FoodField::Build(double width, double height, double cell_size, std::vector<Vec2> positions) {
  MEDEA_CHECK(cell_size > 0);
  positions_ = std::move(positions);
  const std::size_t n = positions_.size();
  // Any cell size gives the same answers (the queries break ties by item id and sort their
  // lists), only faster or slower.
  const double most_cells = kCellsPerItem * static_cast<double>(n) + kCellsAlways;
  layout_ = GridLayout::Cover(width, height, std::max(cell_size, std::sqrt(width * height / most_cells)));
  cell_start_.assign(layout_.CellCount() + 1, 0);
  std::vector<std::uint32_t> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = static_cast<std::uint32_t>(CellY(positions_[i].y) * layout_.nx + CellX(positions_[i].x));
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  slot_item_.assign(n, 0);
  slot_x_.assign(n, 0.0);
  slot_y_.assign(n, 0.0);
  slot_available_.assign(n, 1);
  slot_of_.assign(n, 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t slot = fill[cell_of[i]]++;
    slot_item_[slot] = static_cast<FoodId>(i);
    slot_x_[slot] = positions_[i].x;
    slot_y_[slot] = positions_[i].y;
    slot_of_[i] = slot;
  }
}

void FoodField::SetAllAvailable(bool available) {
  std::fill(slot_available_.begin(), slot_available_.end(), available ? 1 : 0);
}

FoodId FoodField::NearestAvailable(Vec2 p, double range) const {
  const int cx = CellX(p.x), cy = CellY(p.y);
  FoodId best = kNoFood;  // the largest id, so any tie at the range limit goes to an item
  double best_d2 = range * range;
  const std::uint8_t* available = slot_available_.data();
  const double* xs = slot_x_.data();
  const double* ys = slot_y_.data();
  const FoodId* items = slot_item_.data();
  // Scans the cells x0..x1 of row y: one contiguous run of slots.
  const auto row_run = [&](int y, int x0, int x1) {
    x0 = std::max(x0, 0);
    x1 = std::min(x1, layout_.nx - 1);
    if (y < 0 || y >= layout_.ny || x0 > x1) return;
    const std::uint32_t end = cell_start_[static_cast<std::size_t>(y * layout_.nx + x1 + 1)];
    for (std::uint32_t k = cell_start_[static_cast<std::size_t>(y * layout_.nx + x0)]; k < end; ++k) {
      if (!available[k]) continue;
      const double dx = xs[k] - p.x;
      const double dy = ys[k] - p.y;
      const double d2 = dx * dx + dy * dy;
      // Ties go to the lower id, whatever the scanning order.
      if (d2 < best_d2 || (d2 == best_d2 && items[k] < best)) {
        best = items[k];
        best_d2 = d2;
      }
    }
  };
  // Ring k holds the cells at Chebyshev distance k from p's cell; every point of ring k is at
  // least (k - 1) cells away from p. Stop when that bound exceeds the best distance found.
  // Rings past the grid's larger side hold no cell: a sensor range beyond the arena must not
  // cost a scan of empty rings (their count grows as the range squared).
  const double rings = std::min(std::ceil(range * layout_.inv_cell) + 1,
                                static_cast<double>(std::max(layout_.nx, layout_.ny)));
  const int max_ring = static_cast<int>(rings);
  for (int k = 0; k <= max_ring; ++k) {
    const double bound = (k - 1) * layout_.cell;
    if (k > 1 && bound * bound > best_d2) break;
    if (k == 0) {
      row_run(cy, cx, cx);
      continue;
    }
    row_run(cy - k, cx - k, cx + k);
    row_run(cy + k, cx - k, cx + k);
    for (int y = std::max(cy - k + 1, 0); y <= std::min(cy + k - 1, layout_.ny - 1); ++y) {
      row_run(y, cx - k, cx - k);
      row_run(y, cx + k, cx + k);
    }
  }
  return best;
}

void FoodField::AvailableWithin(Vec2 p, double radius, std::vector<FoodId>* out) const {
  const std::size_t first = out->size();
  const double r2 = radius * radius;
  for (int y = CellY(p.y - radius); y <= CellY(p.y + radius); ++y) {
    const std::uint32_t begin = cell_start_[static_cast<std::size_t>(y * layout_.nx + CellX(p.x - radius))];
    const std::uint32_t end = cell_start_[static_cast<std::size_t>(y * layout_.nx + CellX(p.x + radius) + 1)];
    for (std::uint32_t k = begin; k < end; ++k) {
      const double dx = slot_x_[k] - p.x;
      const double dy = slot_y_[k] - p.y;
      if (slot_available_[k] && dx * dx + dy * dy <= r2) out->push_back(slot_item_[k]);
    }
  }
  if (out->size() - first > 1) std::sort(out->begin() + static_cast<std::ptrdiff_t>(first), out->end());
}

}  // namespace medea
