// The robots part of proximity sensing (engine/sensors.cpp): the eight rays of one robot cast at
// the discs of its neighbours in the snapshot, and optionally, found in the same pass, the robots
// within radio range and the robots nearby (candidates for contact tests). Internal to sensors.cpp, which compiles it for 4 lanes (SSE2, NEON) and, on
// x86-64 CPUs that have it, 8 lanes (AVX2). On CPUs with AVX-512 the same algorithm runs from
// neighbour_rays_avx512.h, written with intrinsics (8 lanes on 256-bit registers), with the
// exact radio test and the exact ray tests in double vectors.
//
// Candidates come from the snapshot's runs around the robot (one per grid row of the square of
// half-side reach). A filter runs first, in single
// precision, W candidates at a time and without branches: it keeps a neighbour when its centre is
// within reach and within a radius of one of the four lines that carry the eight rays, and names
// the ray on the disc's side of that line. Single precision cannot decide a hit, so the filter is
// conservative: a margin (a few hundredths of a pixel, growing with the arena) hundreds of times
// its rounding error on the strips, and sign tests where a real hit is more than a radius away
// from the sign change (a ray's disc lies at least one radius ahead of its origin, unless the
// discs are in contact, which names all eight rays). RayVsDiscUnbounded then decides each named
// ray exactly in double precision. Testing a ray that cannot hit changes nothing, so the readings
// are exactly those of testing every ray against every disc, whatever W, and the filter's
// decisions are themselves the same for every W (the same IEEE single-precision operations per
// lane).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "common/ids.h"
#include "engine/neighbour_snapshot.h"
#include "engine/world.h"
#include "geometry/ray_cast.h"

namespace medea::neighbour_rays {

// One robot's eight rays, coordinate by coordinate (origins on the body edge, unit directions).
struct RaySet {
  alignas(32) double ox[kProximityRays];
  alignas(32) double oy[kProximityRays];
  alignas(32) double dx[kProximityRays];
  alignas(32) double dy[kProximityRays];
  Vec2 Origin(int k) const { return {ox[k], oy[k]}; }
  Vec2 Direction(int k) const { return {dx[k], dy[k]}; }
};

// Everything the pass reads: one robot's rays and its view of the snapshot.
struct Query {
  const RaySet* rays;
  double* best;         // in: current minimum per ray; out: updated
  Vec2 p;
  double c, s;          // heading cosine and sine
  double radius;        // robot radius
  std::uint32_t self_slot;
  float reach_f, strip_f, contact_f;  // filter bounds, margins included
  double radio2 = 0;    // exact radio bound (squared)
  float radio_f = 0;    // its filter bound: d2 beyond radio_f^2 is surely out of range
  float radio_inner_f = 0;  // d2 within radio_inner_f^2 is surely in range
  std::vector<RobotId>* within = nullptr;  // null: no radio pass
  // The nearby list (NearbyRobots in sensors.h): candidates with float d2 < nearby_f^2 are
  // stored at nearby[*nearby_count ...] while the count is below kNearbyCapacity, and counted.
  float nearby_f = 0;
  RobotId* nearby = nullptr;  // null: no list; room for kNearbyCapacity + 8
  std::uint32_t* nearby_count = nullptr;
  const NeighbourSnapshot* snapshot;
};

struct Run {
  std::uint32_t begin, end;
};

// The filter's single-precision bounds, computed from the query in one place for every kernel
// (the AVX-512 one too), so that all make the same decisions.
struct FilterBounds {
  float reach2, contact2, radio2, nearby2;  // squared: compared with d2
  float strip;           // |y| <= strip: within a radius (and the margin) of the line y = 0
  float strip_diagonal;  // |x - y| <= strip_diagonal: the same of the line x = y
};
[[gnu::always_inline]] inline FilterBounds FilterBoundsOf(const Query& q) {
  // The distance to the line x = y is |x - y| / sqrt(2). Widening the bound by 1e-4 covers the
  // rounding of sqrt(2) and of the product many times over: no disc in the strip is dropped.
  return FilterBounds{.reach2 = q.reach_f * q.reach_f,
                      .contact2 = q.contact_f * q.contact_f,
                      .radio2 = q.radio_f * q.radio_f,
                      .nearby2 = q.nearby_f * q.nearby_f,
                      .strip = q.strip_f,
                      .strip_diagonal = q.strip_f * 1.41421356f * 1.0001f};
}

// The snapshot's arrays the pass reads, by slot.
struct SnapshotArrays {
  const double* xs;
  const double* ys;
  const RobotId* ids;
  const float* fxs;
  const float* fys;
};
[[gnu::always_inline]] inline SnapshotArrays ArraysOf(const NeighbourSnapshot& snapshot) {
  return SnapshotArrays{snapshot.xs(), snapshot.ys(), snapshot.ids(), snapshot.xs_float(),
                        snapshot.ys_float()};
}

inline constexpr std::uint32_t kMaxChunk = 64;  // candidates filtered per chunk
inline constexpr std::uint32_t kNearbyCapacity = 24;  // NearbyRobots::kCapacity

using F4 = float __attribute__((vector_size(16)));
using I4 = int __attribute__((vector_size(16)));

// Bit l set when lane l of a 4-lane comparison result is true.
[[gnu::always_inline]] inline unsigned LaneMask4(I4 m) {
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
inline constexpr std::array<LanePack, 16> kLanePacks = [] {
  std::array<LanePack, 16> packs{};
  for (unsigned mask = 0; mask < 16; ++mask) {
    for (int l = 0; l < 4; ++l) {
      if (mask & (1u << l)) packs[mask].lane[packs[mask].count++] = l;
    }
  }
  return packs;
}();

// Appends base + l for every set lane l of a 4-lane mask to out[*n ..], writing four entries.
// REQUIRES: out has room for *n + 4 entries.
[[gnu::always_inline]] inline void AppendLanes4(unsigned mask, std::uint32_t base,
                                                std::uint32_t* out, std::uint32_t* n) {
  I4 lanes;
  std::memcpy(&lanes, kLanePacks[mask].lane, sizeof lanes);
  const I4 indices = lanes + static_cast<int>(base);
  std::memcpy(out + *n, &indices, sizeof indices);
  *n += kLanePacks[mask].count;
}

// Vector types of W lanes (a dependent vector_size is not accepted, hence the specialisations).
template <int W>
struct VectorTypes;
template <>
struct VectorTypes<4> {
  using F = F4;
  using I = I4;
};
template <>
struct VectorTypes<8> {
  using F = float __attribute__((vector_size(32)));
  using I = int __attribute__((vector_size(32)));
};

// W lanes of single-precision candidates (W = 4 or 8).
template <int W>
struct Lanes {
  using F = typename VectorTypes<W>::F;
  using I = typename VectorTypes<W>::I;
  [[gnu::always_inline]] static F Splat(float v) { return F{} + v; }
  [[gnu::always_inline]] static I SplatI(int v) { return I{} + v; }
  [[gnu::always_inline]] static F Abs(F v) {
    I bits;
    std::memcpy(&bits, &v, sizeof v);
    bits &= 0x7fffffff;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  [[gnu::always_inline]] static I Iota() {
    I v{};
    for (int l = 0; l < W; ++l) v[l] = l;
    return v;
  }
  // Appends base + l for every lane l of m that is true, four lanes at a time.
  [[gnu::always_inline]] static void Append(I m, std::uint32_t base, std::uint32_t* out,
                                            std::uint32_t* n) {
    for (int half = 0; half < W / 4; ++half) {
      I4 part;
      std::memcpy(&part, reinterpret_cast<const char*>(&m) + 16 * half, sizeof part);
      AppendLanes4(LaneMask4(part), base + 4 * static_cast<std::uint32_t>(half), out, n);
    }
  }
};

// Casts q's rays at the candidates of `runs` and collects its radio neighbours, in run order.
// REQUIRES: the snapshot pads its float arrays by at least W - 1 entries.
template <int W>
[[gnu::always_inline]] inline void CastAtRuns(const Query& q, const Run* runs, std::size_t run_count) {
  using L = Lanes<W>;
  using F = typename L::F;
  using I = typename L::I;
  static_assert(NeighbourSnapshot::kPadding >= W);
  const auto [xs, ys, ids, fxs, fys] = ArraysOf(*q.snapshot);
  const FilterBounds bounds = FilterBoundsOf(q);
  const F reach2 = L::Splat(bounds.reach2);
  const F contact2 = L::Splat(bounds.contact2);
  const F radio2 = L::Splat(bounds.radio2);
  const F t = L::Splat(bounds.strip), td = L::Splat(bounds.strip_diagonal);
  const F zero = L::Splat(0.0f);
  const F px = L::Splat(static_cast<float>(q.p.x)), py = L::Splat(static_cast<float>(q.p.y));
  const F vc = L::Splat(static_cast<float>(q.c)), vs = L::Splat(static_cast<float>(q.s));
  const I self_slot = L::SplatI(static_cast<int>(q.self_slot));
  const I iota = L::Iota();
  const bool radio = q.within != nullptr;
  const F nearby2 = L::Splat(bounds.nearby2);
  double* best = q.best;

  std::uint32_t passing[kMaxChunk + W];
  std::uint32_t rays_of[kMaxChunk + W];  // by index - chunk
  std::uint32_t heard[kMaxChunk + W];
  std::uint32_t near[kMaxChunk + W];
  for (std::size_t r = 0; r < run_count; ++r) {
    for (std::uint32_t chunk = runs[r].begin; chunk < runs[r].end; chunk += kMaxChunk) {
      const std::uint32_t chunk_end = std::min(runs[r].end, chunk + kMaxChunk);
      const I last = L::SplatI(static_cast<int>(chunk_end));
      std::uint32_t n = 0, n_heard = 0, n_near = 0;
      // Pass 1: filter W at a time. Lanes past the chunk (the snapshot pads its arrays, so the
      // reads are safe) and the robot itself are masked out.
      for (std::uint32_t i = chunk; i < chunk_end; i += W) {
        F fx, fy;
        std::memcpy(&fx, fxs + i, sizeof fx);
        std::memcpy(&fy, fys + i, sizeof fy);
        const F dx = fx - px, dy = fy - py;
        const F d2 = dx * dx + dy * dy;
        // Bearing in the robot's frame: x along the heading, y to its left.
        const F x = dx * vc + dy * vs;
        const F y = dy * vc - dx * vs;
        const F m = x - y, s = x + y;
        const I on_0_4 = L::Abs(y) <= t;   // the line of rays 0 and 4 (y = 0)
        const I on_2_6 = L::Abs(x) <= t;   // rays 2 and 6 (x = 0)
        const I on_1_5 = L::Abs(m) <= td;  // rays 1 and 5 (x = y)
        const I on_3_7 = L::Abs(s) <= td;  // rays 3 and 7 (x = -y)
        // Of a line's two rays, the one on the disc's side: a ray's own bit when its along
        // coordinate is >= 0, the opposite ray's bit otherwise (bit ^ (ge & (bit | opposite))).
        const I rays = (on_0_4 & (16 ^ ((x >= zero) & 17))) | (on_1_5 & (32 ^ ((s >= zero) & 34))) |
                       (on_2_6 & (64 ^ ((y >= zero) & 68))) | (on_3_7 & (128 ^ ((m <= zero) & 136))) |
                       ((d2 < contact2) & 255);
        const I index = L::SplatI(static_cast<int>(i)) + iota;
        const I valid = (index < last) & (index != self_slot);
        const I named = rays & (d2 <= reach2) & valid;
        std::memcpy(rays_of + (i - chunk), &named, sizeof named);
        L::Append(named != 0, i, passing, &n);
        if (radio) L::Append((d2 <= radio2) & valid, i, heard, &n_heard);
        if (q.nearby != nullptr) L::Append((d2 < nearby2) & valid, i, near, &n_near);
      }
      // The nearby list, in snapshot order, as far as it has room.
      for (std::uint32_t j = 0; j < n_near; ++j) {
        const std::uint32_t at = (*q.nearby_count)++;
        if (at < kNearbyCapacity) q.nearby[at] = ids[near[j]];
      }
      // Pass 2: exact ray tests for the rays named.
      for (std::uint32_t j = 0; j < n; ++j) {
        const std::uint32_t i = passing[j];
        const Vec2 centre{xs[i], ys[i]};
        std::uint32_t rays = rays_of[i - chunk];
        do {
          const int k = __builtin_ctz(rays);
          rays &= rays - 1;
          best[k] = std::min(best[k], RayVsDiscUnbounded(q.rays->Origin(k), q.rays->Direction(k),
                                                         centre, q.radius));
        } while (rays != 0);
      }
      // Exact radio test, in snapshot order, compacted without branches.
      if (n_heard != 0) {
        std::vector<RobotId>& within = *q.within;
        const std::size_t old_size = within.size();
        within.resize(old_size + n_heard);
        RobotId* write = within.data() + old_size;
        std::uint32_t kept = 0;
        for (std::uint32_t j = 0; j < n_heard; ++j) {
          const std::uint32_t i = heard[j];
          const double dx = xs[i] - q.p.x;
          const double dy = ys[i] - q.p.y;
          write[kept] = ids[i];
          kept += static_cast<std::uint32_t>(dx * dx + dy * dy <= q.radio2);
        }
        within.resize(old_size + kept);
      }
    }
  }
}

}  // namespace medea::neighbour_rays
