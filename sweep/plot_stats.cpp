#include "sweep/plot_stats.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"

namespace medea {

Interval WilsonInterval(std::uint64_t successes, std::uint64_t trials, double z) {
  MEDEA_CHECK(trials > 0 && successes <= trials);
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  // At 0 and at n successes the bound is exactly 0 or 1; rounding would leave it a hair inside.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace medea
