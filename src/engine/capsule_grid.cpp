#include "engine/capsule_grid.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "geometry/ray_cast.h"

namespace medea {

void CapsuleGrid::Build(const std::vector<Capsule>& capsules, double width, double height,
                        double cell_size, double reach) {
  MEDEA_CHECK(cell_size > 0);
  inv_cell_ = 1.0 / cell_size;
  nx_ = std::max(1, static_cast<int>(std::ceil(width * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height * inv_cell_)));
  cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  // The cell's centre and half diagonal bound every point of the cell (with slack for the
  // clamping of points just outside the arena).
  const double half_diagonal = 0.5 * cell_size * std::sqrt(2.0) + 1.0;
  for (int cy = 0; cy < ny_; ++cy) {
    for (int cx = 0; cx < nx_; ++cx) {
      const Vec2 centre{(cx + 0.5) * cell_size, (cy + 0.5) * cell_size};
      for (std::uint32_t i = 0; i < capsules.size(); ++i) {
        const Capsule& c = capsules[i];
        const double limit = half_diagonal + reach + c.half_width;
        if (PointSegmentDistanceSquared(centre, c.a, c.b) <= limit * limit) {
          cells_[static_cast<std::size_t>(cy * nx_ + cx)].push_back(i);
        }
      }
    }
  }
}

}  // namespace medea
