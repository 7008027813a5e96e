// Proximity rays are cast with exact geometry (geometry/ray_cast.h). Each ray's value is the
// minimum hit distance over every shape in reach; a minimum of doubles does not depend on the
// order the shapes are visited in, so the grid's cell order cannot change a sensor value.
#include "engine/sensors.h"

// Every function of neighbour_rays.h that takes or returns a 32-byte vector is always inlined
// into the AVX2 entry point below, and the AVX-512 kernel passes no vector across a call, so no
// call passes one across the ABI GCC warns about (the warning comes at the end of the file, so
// it is silenced for the file).
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <optional>
#include <string>

#include "common/check.h"
#include "common/cpu_features.h"
#include "engine/neighbour_rays.h"
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(MEDEA_SENSING_4_LANES_ONLY)
#define MEDEA_HAVE_WIDE_KERNELS 1
#include "engine/neighbour_rays_avx512.h"
#endif
#include "geometry/ray_cast.h"
#include "numeric/angle_arrays.h"
#include "numeric/det_math.h"
#include "numeric/lanes.h"

namespace medea {
static_assert(NearbyRobots::kCapacity == neighbour_rays::kNearbyCapacity);

namespace {

// Ray directions relative to the heading, k * 45 degrees: exact constants, so rotating the
// heading's (cos, sin) by them costs no transcendental call.
constexpr double kHalfSqrt2 = 0.70710678118654752440;
constexpr double kRayCos[kProximityRays] = {1, kHalfSqrt2, 0, -kHalfSqrt2, -1, -kHalfSqrt2, 0, kHalfSqrt2};
constexpr double kRaySin[kProximityRays] = {0, kHalfSqrt2, 1, kHalfSqrt2, 0, -kHalfSqrt2, -1, -kHalfSqrt2};

// Three kernels give the same readings (see neighbour_rays.h): CastAtRuns<W> compiled for 4
// lanes everywhere and for 8 where the CPU has AVX2, and the AVX-512 one written with intrinsics,
// 8 lanes on 256-bit registers (neighbour_rays_avx512.h). Chosen once, at run time
// (SensingKernels).
using CastFunction = void (*)(const neighbour_rays::Query&, const neighbour_rays::Run*, std::size_t);

void CastAtRuns4(const neighbour_rays::Query& q, const neighbour_rays::Run* runs, std::size_t n) {
  neighbour_rays::CastAtRuns<4>(q, runs, n);
}

#if defined(MEDEA_HAVE_WIDE_KERNELS)
__attribute__((target("avx2"))) void CastAtRuns8(const neighbour_rays::Query& q,
                                                 const neighbour_rays::Run* runs, std::size_t n) {
  neighbour_rays::CastAtRuns<8>(q, runs, n);
}
#endif

// The wide kernels only where this build has them (MEDEA_SENSING_4_LANES_ONLY leaves them out).
bool CanRunAvx2Kernel() {
#if defined(MEDEA_HAVE_WIDE_KERNELS)
  return CpuHasAvx2();
#else
  return false;
#endif
}
bool CanRunAvx512Kernel() {
#if defined(MEDEA_HAVE_WIDE_KERNELS)
  return CpuHasAvx512Kernels();
#else
  return false;
#endif
}

CastFunction CastFor(SensingKernel kernel) {
  switch (kernel) {
    case SensingKernel::k4Lanes:
      return CastAtRuns4;
#if defined(MEDEA_HAVE_WIDE_KERNELS)
    case SensingKernel::k8LanesAvx2:
      if (CanRunAvx2Kernel()) return CastAtRuns8;
      break;
    case SensingKernel::k8LanesAvx512:
      if (CanRunAvx512Kernel()) return neighbour_rays::CastAtRuns8Avx512;
      break;
#else
    default:
      break;
#endif
  }
  MEDEA_CHECK(false && "sensing kernel not available on this CPU or build");
  return CastAtRuns4;
}

// c ? a : b without a branch (GCC turns the ternary into one here, and its direction changes
// from robot to robot).
[[gnu::always_inline]] inline double SelectBits(bool c, double a, double b) {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(c);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) |
                               (std::bit_cast<std::uint64_t>(b) & ~mask));
}

using dm::lanes::F64x2;
using dm::lanes::Abs;
using dm::lanes::Select;

void Sense(CastFunction cast, const World& world, const RobotTable& robots,
           const NeighbourSnapshot& snapshot, RobotId self, double* out, double radio_radius,
           std::vector<RobotId>* within, NearbyRobots* nearby);

}  // namespace

const char* SensingKernelName(SensingKernel kernel) {
  switch (kernel) {
    case SensingKernel::k4Lanes: return "4 lanes";
    case SensingKernel::k8LanesAvx2: return "8 lanes (AVX2)";
    case SensingKernel::k8LanesAvx512: return "8 lanes (AVX-512, 256-bit)";
  }
  return "?";
}

std::vector<SensingKernel> SensingKernels() {
  std::vector<SensingKernel> kernels;
  // The AVX-512 kernel first: the fastest where measured (docs/performance.md, "Sensing kernels").
  if (CanRunAvx512Kernel()) kernels.push_back(SensingKernel::k8LanesAvx512);
  if (CanRunAvx2Kernel()) kernels.push_back(SensingKernel::k8LanesAvx2);
  kernels.push_back(SensingKernel::k4Lanes);
  return kernels;
}

namespace {
std::optional<SensingKernel> g_forced_kernel;
}  // namespace

SensingKernel ActiveSensingKernel() {
  return g_forced_kernel ? *g_forced_kernel : SensingKernels().front();
}

const char* SensingKernelKey(SensingKernel kernel) {
  switch (kernel) {
    case SensingKernel::k4Lanes: return "4";
    case SensingKernel::k8LanesAvx2: return "avx2";
    case SensingKernel::k8LanesAvx512: return "avx512";
  }
  return "?";
}

Result<SensingKernel> ForceSensingKernel(std::string_view key) {
  std::string runnable;
  for (SensingKernel kernel : SensingKernels()) {
    if (key == SensingKernelKey(kernel)) {
      g_forced_kernel = kernel;
      return kernel;
    }
    runnable += std::string(runnable.empty() ? "" : ", ") + SensingKernelKey(kernel);
  }
  const bool known = key == "4" || key == "avx2" || key == "avx512";
  return Error{std::string("sensing kernel \"") + std::string(key) + "\" " +
               (known ? "cannot run on this CPU or build" : "is not a kernel") +
               "; this machine runs: " + runnable};
}

void SenseProximity(const World& world, const RobotTable& robots,
                    const NeighbourSnapshot& snapshot, RobotId self, double* out,
                    double radio_radius, std::vector<RobotId>* within, NearbyRobots* nearby) {
  static const CastFunction cast = CastFor(ActiveSensingKernel());
  Sense(cast, world, robots, snapshot, self, out, radio_radius, within, nearby);
}

void SenseProximityWithKernel(SensingKernel kernel, const World& world, const RobotTable& robots,
                              const NeighbourSnapshot& snapshot, RobotId self, double* out,
                              double radio_radius, std::vector<RobotId>* within,
                              NearbyRobots* nearby) {
  Sense(CastFor(kernel), world, robots, snapshot, self, out, radio_radius, within, nearby);
}

namespace {

// A robot's eight rays, from where it stands (p) and faces (c, s): their directions and their
// origins on its rim, two at a time (16-byte vectors are native on every x86-64 and ARM64 CPU,
// and wider generic vectors went through the stack on SSE2), with element-wise IEEE operations,
// the scalar ones per ray. Each ray's nearest hit starts at the sensor range.
void AimRays(Vec2 p, double c, double s, double radius, double range,
             neighbour_rays::RaySet* rays, F64x2* best) {
  for (int pair = 0; pair < kProximityRays / 2; ++pair) {
    F64x2 rc, rs;
    std::memcpy(&rc, kRayCos + 2 * pair, sizeof rc);
    std::memcpy(&rs, kRaySin + 2 * pair, sizeof rs);
    const F64x2 dx = c * rc - s * rs, dy = s * rc + c * rs;
    const F64x2 ox = p.x + radius * dx, oy = p.y + radius * dy;
    std::memcpy(rays->dx + 2 * pair, &dx, sizeof dx);
    std::memcpy(rays->dy + 2 * pair, &dy, sizeof dy);
    std::memcpy(rays->ox + 2 * pair, &ox, sizeof ox);
    std::memcpy(rays->oy + 2 * pair, &oy, sizeof oy);
    best[pair] = F64x2{range, range};
  }
}

// Walls. The ray starts inside the arena (or on its border), so it leaves the rectangle through
// the nearest of the four border lines it crosses going forward: a division per axis, no segment
// test, and only for an axis whose walls are within reach (otherwise every such quotient is at
// least the gap, beyond the range, and would not be kept).
void SenseWalls(const World& world, Vec2 p, double reach, const neighbour_rays::RaySet& rays,
                F64x2* best) {
  const double w = world.width(), h = world.height();
  const bool near_x = p.x <= reach || p.x >= w - reach;
  const bool near_y = p.y <= reach || p.y >= h - reach;
  if (!near_x && !near_y) return;
  // The border line ahead along an axis is at `gap`, and the ray advances |d| per unit along it,
  // so it is hit at gap / |d|, kept when it is a hit (>= 0) nearer than the ray's best: without
  // branches, since the rays' signs change from robot to robot. (-a / b and a / -b are the same
  // IEEE quotient, so the bits are those of dividing by the signed component; d = 0 gives inf or
  // NaN, which are never kept.) Per ray, x before y, as one by one.
  for (int pair = 0; pair < kProximityRays / 2; ++pair) {
    F64x2 ox, oy, dx, dy;
    std::memcpy(&ox, rays.ox + 2 * pair, sizeof ox);
    std::memcpy(&oy, rays.oy + 2 * pair, sizeof oy);
    std::memcpy(&dx, rays.dx + 2 * pair, sizeof dx);
    std::memcpy(&dy, rays.dy + 2 * pair, sizeof dy);
    F64x2& b = best[pair];
    if (near_x) {
      const F64x2 t = Select(dx < 0.0, ox, w - ox) / Abs(dx);
      b = Select((t >= 0.0) & (t < b), t, b);
    }
    if (near_y) {
      const F64x2 t = Select(dy < 0.0, oy, h - oy) / Abs(dy);
      b = Select((t >= 0.0) & (t < b), t, b);
    }
  }
}

// Obstacles (an open arena has none: no grid lookup). A hit is kept when it is one (>= 0) nearer
// than the ray's best, by bits, not a branch.
void SenseObstacles(const World& world, Vec2 p, const neighbour_rays::RaySet& rays,
                    double* best) {
  const auto& obstacles = world.obstacles();
  if (obstacles.empty()) return;
  const double radius = world.robot_radius(), range = world.spec().sensor_range;
  for (std::uint32_t i : world.ObstaclesInSensorReach(p)) {
    const Capsule& cap = obstacles[i];
    // The grid cell's list is for any point of the cell; most of its capsules are out of this
    // robot's reach (edge + range), which one distance test settles for all eight rays.
    const double limit = radius + range + cap.half_width;
    if (PointSegmentDistanceSquared(p, cap.a, cap.b) > limit * limit) continue;
    for (int k = 0; k < kProximityRays; ++k) {
      const double t = RayVsCapsule(rays.Origin(k), rays.Direction(k), best[k], cap.a, cap.b,
                                    cap.half_width);
      best[k] = SelectBits((t >= 0) & (t < best[k]), t, best[k]);
    }
  }
}

// Robots whose disc a ray can reach (neighbour_rays.h), and the radio neighbours with them (the
// radio circle lies inside the reach circle), and the nearby list.
void SenseRobots(CastFunction cast, const World& world, const NeighbourSnapshot& snapshot,
                 RobotId self, Vec2 p, double c, double s, const neighbour_rays::RaySet& rays,
                 double* best, double radio_radius, std::vector<RobotId>* within,
                 NearbyRobots* nearby) {
  const double radius = world.robot_radius();
  const double reach = world.spec().sensor_range + 2 * radius;
  const float margin = static_cast<float>(0.05 + 1e-5 * std::max(world.width(), world.height()));
  neighbour_rays::Query query;
  query.rays = &rays;
  query.best = best;
  query.p = p;
  query.c = c;
  query.s = s;
  query.radius = radius;
  query.self_slot = snapshot.slot_of(self);
  query.reach_f = static_cast<float>(reach) + margin;
  query.strip_f = static_cast<float>(radius) + margin;
  query.contact_f = static_cast<float>(2 * radius) + margin;
  query.radio2 = radio_radius * radio_radius;
  // The radio bounds decide, not only filter (the AVX-512 kernel counts a robot within the inner
  // one as heard), so their margin also grows with the radius, for float's error on d2.
  const float radio_margin = margin + static_cast<float>(1e-5 * radio_radius);
  query.radio_f = static_cast<float>(radio_radius) + radio_margin;
  query.radio_inner_f = std::max(0.0f, static_cast<float>(radio_radius) - radio_margin);
  query.within = within;
  if (nearby != nullptr) {
    // A superset, so the margin only widens it.
    nearby->count = 0;
    query.nearby_f = static_cast<float>(nearby->radius) + margin;
    query.nearby = nearby->ids;
    query.nearby_count = &nearby->count;
  }
  query.snapshot = &snapshot;
  // The runs are gathered first and filtered together (a few per query: one per grid row).
  neighbour_rays::Run runs[8];
  std::size_t run_count = 0;
  snapshot.ForEachRunAround(p, reach, [&](std::uint32_t begin, std::uint32_t end) {
    if (run_count == std::size(runs)) {
      cast(query, runs, run_count);
      run_count = 0;
    }
    runs[run_count++] = {begin, end};
  });
  if (run_count != 0) cast(query, runs, run_count);
}

// Scaled to [0, 1]. When the range is a power of two (64 by default), 1 / range is exact and
// multiplying by it is the same correctly rounded result as dividing, without eight divisions.
void ScaleReadings(const double* best, double range, double* out) {
  const bool range_is_power_of_two =
      (std::bit_cast<std::uint64_t>(range) & ((std::uint64_t{1} << 52) - 1)) == 0 && range >= 1 &&
      range <= 0x1p1000;
  if (range_is_power_of_two) {
    const double inverse = 1.0 / range;
    for (int k = 0; k < kProximityRays; ++k) out[k] = best[k] * inverse;
  } else {
    for (int k = 0; k < kProximityRays; ++k) out[k] = best[k] / range;
  }
}

void Sense(CastFunction cast, const World& world, const RobotTable& robots,
           const NeighbourSnapshot& snapshot, RobotId self, double* out, double radio_radius,
           std::vector<RobotId>* within, NearbyRobots* nearby) {
  const double range = world.spec().sensor_range;
  const double radius = world.robot_radius();
  const Vec2 p = robots.position[self];
  const double s = robots.heading_sin[self], c = robots.heading_cos[self];
  neighbour_rays::RaySet rays;
  F64x2 best_v[kProximityRays / 2];
  AimRays(p, c, s, radius, range, &rays, best_v);
  SenseWalls(world, p, radius + range, rays, best_v);
  alignas(32) double best[kProximityRays];
  std::memcpy(best, best_v, sizeof best);
  SenseObstacles(world, p, rays, best);
  SenseRobots(cast, world, snapshot, self, p, c, s, rays, best, radio_radius, within, nearby);
  ScaleReadings(best, range, out);
}

}  // namespace

void SenseLandmark(const World& world, const RobotTable& robots, const RobotId* ids, std::size_t n,
                   Vec2 target, double* out, std::size_t stride, LandmarkScratch* scratch) {
  scratch->dx.resize(n);
  scratch->dy.resize(n);
  scratch->bearing.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d = target - robots.position[ids[i]];
    scratch->dx[i] = d.x;
    scratch->dy[i] = d.y;
    const double distance = Length(d) / world.diagonal();
    out[i * stride + 1] = distance > 1.0 ? 1.0 : distance;
  }
  double* bearing = scratch->bearing.data();
  dm::Atan2Array(scratch->dy.data(), scratch->dx.data(), bearing, n);
  for (std::size_t i = 0; i < n; ++i) bearing[i] -= robots.heading[ids[i]];
  dm::WrapAngleArray(bearing, n);
  for (std::size_t i = 0; i < n; ++i) out[i * stride] = bearing[i] / dm::kPi;
}

}  // namespace medea
