// Proximity rays are cast with exact geometry (geometry/ray_cast.h). Each ray's value is the
// minimum hit distance over every shape in reach; a minimum of doubles does not depend on the
// order the shapes are visited in, so the grid's cell order cannot change a sensor value.
#include "engine/sensors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "geometry/ray_cast.h"
#include "numeric/det_math.h"

namespace medea {
namespace {

// Ray directions relative to the heading, k * 45 degrees: exact constants, so rotating the
// heading's (cos, sin) by them costs no transcendental call.
constexpr double kHalfSqrt2 = 0.70710678118654752440;
constexpr double kRayCos[kProximityRays] = {1, kHalfSqrt2, 0, -kHalfSqrt2, -1, -kHalfSqrt2, 0, kHalfSqrt2};
constexpr double kRaySin[kProximityRays] = {0, kHalfSqrt2, 1, kHalfSqrt2, 0, -kHalfSqrt2, -1, -kHalfSqrt2};

constexpr std::uint32_t kMaxRun = 64;  // candidates filtered per chunk

// Single-precision lanes for the neighbour filter (GCC/Clang vector extensions).
using F4 = float __attribute__((vector_size(16)));
using I4 = int __attribute__((vector_size(16)));
inline F4 Splat4(float v) { return F4{v, v, v, v}; }
inline I4 SplatI4(int v) { return I4{v, v, v, v}; }

// Bit l set when lane l of a comparison result is true.
inline unsigned LaneMask(I4 m) {
#if defined(__SSE__)
  return static_cast<unsigned>(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
#else
  return static_cast<unsigned>((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
}

// Left-packing without branches: for a 4-bit lane mask, the set lanes in order (then zeros) and
// how many there are. Storing base + lanes and advancing by count appends the set lanes.
struct alignas(16) LanePack {
  int lane[4];
  std::uint32_t count;
};
constexpr std::array<LanePack, 16> kLanePacks = [] {
  std::array<LanePack, 16> packs{};
  for (unsigned mask = 0; mask < 16; ++mask) {
    for (int l = 0; l < 4; ++l) {
      if (mask & (1u << l)) packs[mask].lane[packs[mask].count++] = l;
    }
  }
  return packs;
}();

// Appends base + l for every set lane l of mask to out[*n ..], writing four entries.
// REQUIRES: out has room for *n + 4 entries.
inline void AppendLanes(unsigned mask, std::uint32_t base, std::uint32_t* out, std::uint32_t* n) {
  I4 lanes;
  std::memcpy(&lanes, kLanePacks[mask].lane, sizeof lanes);
  const I4 indices = SplatI4(static_cast<int>(base)) + lanes;
  std::memcpy(out + *n, &indices, sizeof indices);
  *n += kLanePacks[mask].count;
}

inline F4 Abs(F4 v) {
  I4 bits;
  std::memcpy(&bits, &v, sizeof v);
  bits &= SplatI4(0x7fffffff);
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace

void SenseProximity(const World& world, const RobotTable& robots,
                    const NeighbourSnapshot& snapshot, RobotId self, double* out,
                    double radio_radius, std::vector<RobotId>* within) {
  const double range = world.spec().sensor_range;
  const double radius = world.robot_radius();
  const Vec2 p = robots.position[self];
  const double s = robots.heading_sin[self], c = robots.heading_cos[self];

  Vec2 dirs[kProximityRays];
  Vec2 origins[kProximityRays];
  double best[kProximityRays];
  for (int k = 0; k < kProximityRays; ++k) {
    dirs[k] = Vec2{c * kRayCos[k] - s * kRaySin[k], s * kRayCos[k] + c * kRaySin[k]};
    origins[k] = p + radius * dirs[k];
    best[k] = range;
  }
  auto consider = [&best](int k, double t) {
    if (t >= 0 && t < best[k]) best[k] = t;
  };

  // Walls. The ray starts inside the arena (or on its border), so it leaves the rectangle
  // through the nearest of the four border lines it crosses going forward: a division per axis,
  // no segment test. Only when a wall is within reach.
  const double w = world.width(), h = world.height();
  const double wall_reach = radius + range;
  if (p.x <= wall_reach || p.x >= w - wall_reach || p.y <= wall_reach || p.y >= h - wall_reach) {
    for (int k = 0; k < kProximityRays; ++k) {
      const Vec2 o = origins[k], d = dirs[k];
      if (d.x < 0) consider(k, -o.x / d.x);
      if (d.x > 0) consider(k, (w - o.x) / d.x);
      if (d.y < 0) consider(k, -o.y / d.y);
      if (d.y > 0) consider(k, (h - o.y) / d.y);
    }
  }

  // Obstacles (an open arena has none: no grid lookup).
  const auto& obstacles = world.obstacles();
  if (!obstacles.empty()) {
    for (std::uint32_t i : world.ObstaclesInSensorReach(p)) {
      const Capsule& cap = obstacles[i];
      // The grid cell's list is for any point of the cell; most of its capsules are out of this
      // robot's reach (edge + range), which one distance test settles for all eight rays.
      const double limit = radius + range + cap.half_width;
      if (PointSegmentDistanceSquared(p, cap.a, cap.b) > limit * limit) continue;
      for (int k = 0; k < kProximityRays; ++k) {
        consider(k, RayVsCapsule(origins[k], dirs[k], best[k], cap.a, cap.b, cap.half_width));
      }
    }
  }

  // Robots whose disc a ray can reach: centre within radius + range + radius of ours, and
  // within radius of one of the four lines that carry the eight rays, on the side the ray points
  // to. Most neighbours in reach fail (the strips cover a small part of the disc of reach), so
  // the filter runs first, branch-free, four candidates at a time, and names the rays each
  // survivor can hit; RayVsDisc then decides each of those rays exactly.
  //
  // The filter runs in single precision (GCC/Clang vector extensions of 16 bytes: one SSE2 or
  // NEON register). Single precision cannot decide a hit, so the filter is conservative: a margin
  // (a few hundredths of a pixel, growing with the arena) hundreds of times its rounding error on
  // the strips, and sign tests where a real hit is more than a radius away from the sign change
  // (a ray's disc lies at least one radius ahead of its origin, unless the discs are in contact,
  // which names all eight rays). Testing a ray that cannot hit changes nothing: RayVsDisc finds
  // no hit. So the rays' values are exactly those of testing every ray against every disc.
  const double reach = range + 2 * radius;
  const double* xs = snapshot.xs();
  const double* ys = snapshot.ys();
  const RobotId* ids = snapshot.ids();
  const float margin = static_cast<float>(0.05 + 1e-5 * std::max(world.width(), world.height()));
  const float reach_f = static_cast<float>(reach) + margin;
  const float strip_f = static_cast<float>(radius) + margin;
  const float contact_f = static_cast<float>(2 * radius) + margin;
  const F4 reach2_f = Splat4(reach_f * reach_f);
  const F4 contact2_f = Splat4(contact_f * contact_f);
  const F4 t = Splat4(strip_f), td = Splat4(strip_f * 1.41421356f * 1.0001f);
  const F4 zero = Splat4(0.0f);
  const F4 px = Splat4(static_cast<float>(p.x)), py = Splat4(static_cast<float>(p.y));
  const F4 vc = Splat4(static_cast<float>(c)), vs = Splat4(static_cast<float>(s));
  const float* fxs = snapshot.xs_float();
  const float* fys = snapshot.ys_float();
  // Radio neighbours ride on the same pass: the radio circle lies inside the reach circle.
  const bool radio = within != nullptr;
  const double radio2 = radio_radius * radio_radius;
  const float radio_f = static_cast<float>(radio_radius) + margin;
  const F4 radio2_f = Splat4(radio_f * radio_f);
  const I4 self_slot = SplatI4(static_cast<int>(snapshot.slot_of(self)));
  const I4 lane_offsets = {0, 1, 2, 3};
  snapshot.ForEachRunInCircle(p, reach, [&](std::uint32_t begin, std::uint32_t end) {
    // Pass 1: filter four at a time and compact, without branches, the indices that pass with
    // their rays. The snapshot pads its arrays, so reading up to three entries past a run is
    // safe; those lanes, and the robot itself, are masked out.
    std::uint32_t passing[kMaxRun + 4];
    std::uint32_t rays_of[kMaxRun + 4];  // by index - chunk
    std::uint32_t heard[kMaxRun + 4];
    for (std::uint32_t chunk = begin; chunk < end; chunk += kMaxRun) {
      const std::uint32_t chunk_end = std::min(end, chunk + kMaxRun);
      const I4 last = SplatI4(static_cast<int>(chunk_end));
      std::uint32_t n = 0, n_heard = 0;
      for (std::uint32_t i = chunk; i < chunk_end; i += 4) {
        F4 fx, fy;
        std::memcpy(&fx, fxs + i, sizeof fx);
        std::memcpy(&fy, fys + i, sizeof fy);
        const F4 dx = fx - px, dy = fy - py;
        const F4 d2 = dx * dx + dy * dy;
        // Bearing in the robot's frame: x along the heading, y to its left.
        const F4 x = dx * vc + dy * vs;
        const F4 y = dy * vc - dx * vs;
        const F4 m = x - y, q = x + y;
        // Near a line: |v| <= t, with |v| by clearing the sign bit.
        const I4 on_0_4 = Abs(y) <= t;   // the line of rays 0 and 4 (y = 0)
        const I4 on_2_6 = Abs(x) <= t;   // rays 2 and 6 (x = 0)
        const I4 on_1_5 = Abs(m) <= td;  // rays 1 and 5 (x = y)
        const I4 on_3_7 = Abs(q) <= td;  // rays 3 and 7 (x = -y)
        // Of a line's two rays, the one on the disc's side: a ray's own bit when its along
        // coordinate is >= 0, the opposite ray's bit otherwise (bit ^ (ge & (bit | opposite))).
        const I4 rays = (on_0_4 & (16 ^ ((x >= zero) & 17))) | (on_1_5 & (32 ^ ((q >= zero) & 34))) |
                        (on_2_6 & (64 ^ ((y >= zero) & 68))) | (on_3_7 & (128 ^ ((m <= zero) & 136))) |
                        ((d2 < contact2_f) & 255);
        const I4 index = SplatI4(static_cast<int>(i)) + lane_offsets;
        const I4 valid = (index < last) & (index != self_slot);
        const I4 named = rays & (d2 <= reach2_f) & valid;
        std::memcpy(rays_of + (i - chunk), &named, sizeof named);
        AppendLanes(LaneMask(named != 0), i, passing, &n);
        if (radio) AppendLanes(LaneMask((d2 <= radio2_f) & valid), i, heard, &n_heard);
      }
      // Pass 2: exact ray tests for the few rays named.
      for (std::uint32_t j = 0; j < n; ++j) {
        const std::uint32_t i = passing[j];
        const Vec2 q{xs[i], ys[i]};
        std::uint32_t rays = rays_of[i - chunk];
        do {
          const int k = __builtin_ctz(rays);
          rays &= rays - 1;
          best[k] = RayVsDiscMin(origins[k], dirs[k], best[k], q, radius);
        } while (rays != 0);
      }
      // Exact radio test, in snapshot order, compacted without branches.
      if (n_heard != 0) {
        const std::size_t old_size = within->size();
        within->resize(old_size + n_heard);
        RobotId* write = within->data() + old_size;
        std::uint32_t kept = 0;
        for (std::uint32_t j = 0; j < n_heard; ++j) {
          const std::uint32_t i = heard[j];
          const double dx = xs[i] - p.x;
          const double dy = ys[i] - p.y;
          write[kept] = ids[i];
          kept += static_cast<std::uint32_t>(dx * dx + dy * dy <= radio2);
        }
        within->resize(old_size + kept);
      }
    }
  });
  for (int k = 0; k < kProximityRays; ++k) out[k] = best[k] / range;
}

void SenseLandmark(const World& world, Vec2 position, double heading, Vec2 target, double* out) {
  const Vec2 d = target - position;
  const double bearing = dm::WrapAngle(dm::Atan2(d.y, d.x) - heading);
  out[0] = bearing / dm::kPi;
  const double distance = Length(d) / world.diagonal();
  out[1] = distance > 1.0 ? 1.0 : distance;
}

}  // namespace medea
