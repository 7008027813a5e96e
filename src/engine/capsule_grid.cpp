#include "engine/capsule_grid.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "geometry/ray_cast.h"

namespace medea {

void CapsuleGrid::Build(const std::vector<Capsule>& capsules, double width, double height,
                        double cell_size, double reach) {
  MEDEA_CHECK(cell_size > 0);
  // Without capsules every cell's list is empty: one cell over the arena says so.
  layout_ = GridLayout::Cover(width, height, capsules.empty() ? std::max(width, height) : cell_size);
  cell_start_.assign(layout_.CellCount() + 1, 0);
  indices_.clear();
  // The cell's centre and half diagonal bound every point of the cell (with slack for the
  // clamping of points just outside the arena).
  const double half_diagonal = 0.5 * cell_size * std::sqrt(2.0) + 1.0;
  std::size_t cell = 0;
  for (int cy = 0; cy < layout_.ny; ++cy) {
    for (int cx = 0; cx < layout_.nx; ++cx, ++cell) {
      const Vec2 centre{(cx + 0.5) * cell_size, (cy + 0.5) * cell_size};
      for (std::uint32_t i = 0; i < capsules.size(); ++i) {
        const Capsule& c = capsules[i];
        const double limit = half_diagonal + reach + c.half_width;
        if (PointSegmentDistanceSquared(centre, c.a, c.b) <= limit * limit) indices_.push_back(i);
      }
      cell_start_[cell + 1] = static_cast<std::uint32_t>(indices_.size());
    }
  }
}

}  // namespace medea
