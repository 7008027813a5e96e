// The AVX-512 form of neighbour_rays::CastAtRuns, written with intrinsics: internal to
// sensors.cpp, which calls it only on x86-64 CPUs that have AVX-512 F, VL, BW and DQ (asked at run
// time; nothing else in the program is compiled for AVX-512). It runs on 256-bit registers (8
// float lanes, 4 doubles), with AVX-512's mask registers and compress.
//
// It makes exactly the decisions of CastAtRuns<W> (neighbour_rays.h): the same single-precision
// filter operations per lane, in the same order (separate multiplies and adds: no FMA, which
// would round differently), with the comparisons into mask registers instead of vectors of
// lanes. What reaches a result is decided in double precision with the operations of the scalar
// code, lane by lane: the radio test dx * dx + dy * dy <= radio2 (for the candidates that single
// precision cannot settle: see pass 1), and RayVsDiscUnbounded on (ray, disc) pairs
// several at a time, folded into each ray's minimum in snapshot order as std::min does. So the
// readings and receivers are bit for bit those of the 4- and 8-lane kernels
// (tests/sensors_test.cpp checks every kernel against a brute-force cast).
//
// Why intrinsics: instantiating the generic template with 16 lanes gained nothing over 8 lanes;
// its comparisons produce vectors of lanes and its left-packing runs four lanes at a time
// through a lookup table. Here a comparison is one mask, and the left-packing of a register is
// one compress (register form: vpcompressd to memory is slow on Intel) and a popcount.
//
// Why 256-bit registers: on some CPUs with AVX-512 (several Intel Xeon generations among them),
// 512-bit instructions lower the core's clock for the whole program, not only for the
// code that uses them. Sensing is only part of a step, so a 16-lane version of this kernel on
// 512-bit registers, though faster on its own (bench_sensing), made the whole run
// (bench_two_suns) slower. Taking 16 lanes a step on two 256-bit registers was slower too: it
// wastes more lanes at the end of the short runs. Measurements: docs/performance.md, "Sensing
// kernels".
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/neighbour_rays.h"

#define MEDEA_AVX512_TARGET \
  __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,bmi,bmi2,popcnt")))

namespace medea::neighbour_rays {

// Pass 2 tests (ray, disc) pairs several at a time: ListPairs lists them, disc
// by disc in snapshot order (the named discs' indices in passing[0, n), their rays in
// rays_of[index - chunk]), with the disc centres; returns how many.
[[gnu::always_inline]] inline std::uint32_t ListPairs(const std::uint32_t* passing, std::uint32_t n,
                                                      const std::uint32_t* rays_of,
                                                      std::uint32_t chunk, const double* xs,
                                                      const double* ys, std::uint64_t* pair_ray,
                                                      double* pair_x, double* pair_y) {
  std::uint32_t pairs = 0;
  for (std::uint32_t j = 0; j < n; ++j) {
    const std::uint32_t i = passing[j];
    const double cx = xs[i], cy = ys[i];
    std::uint32_t rays = rays_of[i - chunk];
    do {
      pair_ray[pairs] = static_cast<std::uint64_t>(__builtin_ctz(rays));
      pair_x[pairs] = cx;
      pair_y[pairs] = cy;
      ++pairs;
      rays &= rays - 1;
    } while (rays != 0);
  }
  return pairs;
}

// Folds the pairs' hit parameters into each ray's minimum in list order, as
// best[k] = std::min(best[k], t) does (it keeps the earlier of equal values, so even +0 and -0
// come out as in the scalar fold). min_sd(t, b) is t < b ? t : b, that same operation, without
// the unpredictable branch GCC makes of std::min here.
[[gnu::always_inline]] inline void FoldPairs(const std::uint64_t* pair_ray, const double* pair_t,
                                             std::uint32_t pairs, double* best) {
  for (std::uint32_t j = 0; j < pairs; ++j) {
    double* b = best + pair_ray[j];
    _mm_store_sd(b, _mm_min_sd(_mm_load_sd(pair_t + j), _mm_load_sd(b)));
  }
}

// Appends ids[0, n) to out, 8 at a time (out->insert would call memmove: slower for so few).
MEDEA_AVX512_TARGET inline void AppendIds(const RobotId* ids, std::uint32_t n,
                                          std::vector<RobotId>* out) {
  const std::size_t old_size = out->size();
  out->resize(old_size + n);
  RobotId* write = out->data() + old_size;
  for (std::uint32_t j = 0; j < n; j += 8) {
    const __mmask8 lanes = static_cast<__mmask8>(_bzhi_u32(0xff, n - j));
    _mm256_mask_storeu_epi32(write + j, lanes, _mm256_maskz_loadu_epi32(lanes, ids + j));
  }
}

// REQUIRES: the CPU has AVX-512 F, VL, BW, DQ, BMI2 and POPCNT; the snapshot pads its float and
// id arrays by at least 8 entries.
MEDEA_AVX512_TARGET inline void CastAtRuns8Avx512(const Query& q, const Run* runs,
                                                  std::size_t run_count) {
  constexpr std::uint32_t W = 8;
  static_assert(NeighbourSnapshot::kPadding >= W);
  const auto [xs, ys, ids, fxs, fys] = neighbour_rays::ArraysOf(*q.snapshot);
  // The same single-precision bounds as CastAtRuns<W>.
  const neighbour_rays::FilterBounds bounds = neighbour_rays::FilterBoundsOf(q);
  const __m256 reach2 = _mm256_set1_ps(bounds.reach2);
  const __m256 contact2 = _mm256_set1_ps(bounds.contact2);
  const __m256 t = _mm256_set1_ps(bounds.strip);
  const __m256 td = _mm256_set1_ps(bounds.strip_diagonal);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 px = _mm256_set1_ps(static_cast<float>(q.p.x));
  const __m256 py = _mm256_set1_ps(static_cast<float>(q.p.y));
  const __m256 vc = _mm256_set1_ps(static_cast<float>(q.c));
  const __m256 vs = _mm256_set1_ps(static_cast<float>(q.s));
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i ray_bits = _mm256_set1_epi32(255);
  // Per line, the ray bits for an along coordinate of either sign (see CastAtRuns<W>).
  const __m256i r0 = _mm256_set1_epi32(1), r4 = _mm256_set1_epi32(16);
  const __m256i r1 = _mm256_set1_epi32(2), r5 = _mm256_set1_epi32(32);
  const __m256i r2 = _mm256_set1_epi32(4), r6 = _mm256_set1_epi32(64);
  const __m256i r3 = _mm256_set1_epi32(8), r7 = _mm256_set1_epi32(128);
  const __m256d ppx = _mm256_set1_pd(q.p.x), ppy = _mm256_set1_pd(q.p.y);
  const __m256d exact_radio2 = _mm256_set1_pd(q.radio2);
  const __m256 radio_inner2 = _mm256_set1_ps(q.radio_inner_f * q.radio_inner_f);
  const __m256 radio_outer2 = _mm256_set1_ps(bounds.radio2);
  const bool radio = q.within != nullptr;
  const bool nearby = q.nearby != nullptr;
  const __m256 nearby2 = _mm256_set1_ps(bounds.nearby2);
  std::uint32_t n_nearby = nearby ? *q.nearby_count : 0;
  static_assert(kProximityRays == 8);
  // Rays 0-3 and 4-7 of each coordinate, for permutex2var to pick a pair's ray from.
  const neighbour_rays::RaySet& rays = *q.rays;
  const __m256d ox_lo = _mm256_load_pd(rays.ox), ox_hi = _mm256_load_pd(rays.ox + 4);
  const __m256d oy_lo = _mm256_load_pd(rays.oy), oy_hi = _mm256_load_pd(rays.oy + 4);
  const __m256d dx_lo = _mm256_load_pd(rays.dx), dx_hi = _mm256_load_pd(rays.dx + 4);
  const __m256d dy_lo = _mm256_load_pd(rays.dy), dy_hi = _mm256_load_pd(rays.dy + 4);
  const __m256d rad = _mm256_set1_pd(q.radius);
  const __m256d rr = _mm256_mul_pd(rad, rad);
  const __m256d dzero = _mm256_setzero_pd();
  const __m256d dabs = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  const __m256d infinity = _mm256_set1_pd(kInfinity);
  double* best = q.best;

  alignas(32) std::uint32_t passing[kMaxChunk + W];
  alignas(32) std::uint32_t rays_of[kMaxChunk + W];  // by index - chunk
  alignas(32) RobotId heard[kMaxChunk + W];
  // The (ray, disc) pairs of pass 2: at most 8 per candidate of a chunk.
  alignas(32) std::uint64_t pair_ray[kMaxChunk * kProximityRays + 4];
  alignas(32) double pair_x[kMaxChunk * kProximityRays + 4];
  alignas(32) double pair_y[kMaxChunk * kProximityRays + 4];
  alignas(32) double pair_t[kMaxChunk * kProximityRays + 4];
  for (std::size_t r = 0; r < run_count; ++r) {
    for (std::uint32_t chunk = runs[r].begin; chunk < runs[r].end; chunk += kMaxChunk) {
      const std::uint32_t chunk_end = std::min(runs[r].end, chunk + kMaxChunk);
      // The chunk's lanes that are candidates (1 to 64 of them), the robot itself excluded: one
      // 64-bit mask per chunk, shifted per block (scalar work, off the vector ports).
      std::uint64_t valid_chunk = _bzhi_u64(~std::uint64_t{0}, chunk_end - chunk);
      const std::uint32_t self_offset = q.self_slot - chunk;  // wraps when before the chunk
      valid_chunk &= ~(self_offset < kMaxChunk ? std::uint64_t{1} << self_offset : 0);
      std::uint32_t n = 0, n_heard = 0;
      // Pass 1: the filter 8 at a time, and the exact radio test (the snapshot pads the float
      // and id arrays, so the reads past the chunk are safe; those lanes are masked out).
      for (std::uint32_t i = chunk; i < chunk_end; i += W) {
        const __mmask8 valid = static_cast<__mmask8>(valid_chunk >> (i - chunk));
        const __m256 fx = _mm256_loadu_ps(fxs + i), fy = _mm256_loadu_ps(fys + i);
        const __m256 dx = _mm256_sub_ps(fx, px), dy = _mm256_sub_ps(fy, py);
        const __m256 d2 = _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy));
        // Bearing in the robot's frame: x along the heading, y to its left.
        const __m256 x = _mm256_add_ps(_mm256_mul_ps(dx, vc), _mm256_mul_ps(dy, vs));
        const __m256 y = _mm256_sub_ps(_mm256_mul_ps(dy, vc), _mm256_mul_ps(dx, vs));
        const __m256 m = _mm256_sub_ps(x, y), s = _mm256_add_ps(x, y);
        const __mmask8 on_0_4 = _mm256_cmp_ps_mask(_mm256_and_ps(y, abs_mask), t, _CMP_LE_OQ);
        const __mmask8 on_2_6 = _mm256_cmp_ps_mask(_mm256_and_ps(x, abs_mask), t, _CMP_LE_OQ);
        const __mmask8 on_1_5 = _mm256_cmp_ps_mask(_mm256_and_ps(m, abs_mask), td, _CMP_LE_OQ);
        const __mmask8 on_3_7 = _mm256_cmp_ps_mask(_mm256_and_ps(s, abs_mask), td, _CMP_LE_OQ);
        const __mmask8 x_ge = _mm256_cmp_ps_mask(x, zero, _CMP_GE_OQ);
        const __mmask8 s_ge = _mm256_cmp_ps_mask(s, zero, _CMP_GE_OQ);
        const __mmask8 y_ge = _mm256_cmp_ps_mask(y, zero, _CMP_GE_OQ);
        const __mmask8 m_le = _mm256_cmp_ps_mask(m, zero, _CMP_LE_OQ);
        const __mmask8 contact = _mm256_cmp_ps_mask(d2, contact2, _CMP_LT_OQ);
        // Of a line's two rays, the one on the disc's side; every ray when in contact.
        __m256i rays = _mm256_maskz_mov_epi32(contact, ray_bits);
        rays = _mm256_mask_or_epi32(rays, on_0_4, rays, _mm256_mask_blend_epi32(x_ge, r4, r0));
        rays = _mm256_mask_or_epi32(rays, on_1_5, rays, _mm256_mask_blend_epi32(s_ge, r5, r1));
        rays = _mm256_mask_or_epi32(rays, on_2_6, rays, _mm256_mask_blend_epi32(y_ge, r6, r2));
        rays = _mm256_mask_or_epi32(rays, on_3_7, rays, _mm256_mask_blend_epi32(m_le, r7, r3));
        const __mmask8 near = _mm256_mask_cmp_ps_mask(valid, d2, reach2, _CMP_LE_OQ);
        const __mmask8 named = _mm256_mask_test_epi32_mask(near, rays, rays);
        _mm256_store_si256(reinterpret_cast<__m256i*>(rays_of + (i - chunk)), rays);
        const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(i)), iota);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(passing + n),
                            _mm256_maskz_compress_epi32(named, index));
        n += static_cast<std::uint32_t>(_mm_popcnt_u32(named));
        if (radio) {
          // The radio test in single precision where it is certain: a computed float d2 within
          // the inner bound (radio radius less the margin) is surely within radio range, and one
          // beyond the outer bound (plus the margin) surely is not; the margin is hundreds of
          // times the float error of d2. Only a candidate in the band between, about 0.1 px
          // wide, needs the exact test, dx * dx + dy * dy <= radio2 with the operations of the
          // scalar test: rare, so behind a branch.
          __mmask8 hears = _mm256_mask_cmp_ps_mask(valid, d2, radio_inner2, _CMP_LE_OQ);
          const __mmask8 band =
              _mm256_mask_cmp_ps_mask(valid, d2, radio_outer2, _CMP_LE_OQ) & ~hears;
          if (band != 0) {
            // The double arrays are not padded; masked loads do not read (or fault on) the lanes
            // they leave out.
            const __mmask8 lo = band & 15, hi = band >> 4;
            const __m256d dx0 = _mm256_sub_pd(_mm256_maskz_loadu_pd(lo, xs + i), ppx);
            const __m256d dy0 = _mm256_sub_pd(_mm256_maskz_loadu_pd(lo, ys + i), ppy);
            const __m256d dx1 = _mm256_sub_pd(_mm256_maskz_loadu_pd(hi, xs + i + 4), ppx);
            const __m256d dy1 = _mm256_sub_pd(_mm256_maskz_loadu_pd(hi, ys + i + 4), ppy);
            const __m256d e0 = _mm256_add_pd(_mm256_mul_pd(dx0, dx0), _mm256_mul_pd(dy0, dy0));
            const __m256d e1 = _mm256_add_pd(_mm256_mul_pd(dx1, dx1), _mm256_mul_pd(dy1, dy1));
            hears |= static_cast<__mmask8>(
                _mm256_mask_cmp_pd_mask(lo, e0, exact_radio2, _CMP_LE_OQ) |
                (_mm256_mask_cmp_pd_mask(hi, e1, exact_radio2, _CMP_LE_OQ) << 4));
          }
          const __m256i id = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ids + i));
          _mm256_storeu_si256(reinterpret_cast<__m256i*>(heard + n_heard),
                              _mm256_maskz_compress_epi32(hears, id));
          n_heard += static_cast<std::uint32_t>(_mm_popcnt_u32(hears));
        }
        if (nearby) {
          // The nearby list: stored while it has room (the last store may reach 8 past
          // kNearbyCapacity: the caller's buffer has that room), counted always.
          const __mmask8 close = _mm256_mask_cmp_ps_mask(valid, d2, nearby2, _CMP_LT_OQ);
          const __m256i id = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ids + i));
          _mm256_storeu_si256(
              reinterpret_cast<__m256i*>(q.nearby + std::min(n_nearby, kNearbyCapacity)),
              _mm256_maskz_compress_epi32(close, id));
          n_nearby += static_cast<std::uint32_t>(_mm_popcnt_u32(close));
        }
      }
      // Pass 2: exact ray tests for the rays named, 4 (ray, disc) pairs at a time. The pairs
      // are listed disc by disc in snapshot order, with their centres...
      const std::uint32_t pairs =
          ListPairs(passing, n, rays_of, chunk, xs, ys, pair_ray, pair_x, pair_y);
      // ... then tested with the operations of RayVsDiscUnbounded, lane by lane ...
      for (std::uint32_t j = 0; j < pairs; j += 4) {
        const __mmask8 lanes = static_cast<__mmask8>(_bzhi_u32(0xf, pairs - j));
        const __m256i k = _mm256_maskz_loadu_epi64(lanes, pair_ray + j);
        const __m256d ox = _mm256_permutex2var_pd(ox_lo, k, ox_hi);
        const __m256d oy = _mm256_permutex2var_pd(oy_lo, k, oy_hi);
        const __m256d dx = _mm256_permutex2var_pd(dx_lo, k, dx_hi);
        const __m256d dy = _mm256_permutex2var_pd(dy_lo, k, dy_hi);
        const __m256d mx = _mm256_sub_pd(_mm256_maskz_loadu_pd(lanes, pair_x + j), ox);
        const __m256d my = _mm256_sub_pd(_mm256_maskz_loadu_pd(lanes, pair_y + j), oy);
        const __mmask8 inside = _mm256_cmp_pd_mask(
            _mm256_add_pd(_mm256_mul_pd(mx, mx), _mm256_mul_pd(my, my)), rr, _CMP_LE_OQ);
        const __m256d along = _mm256_add_pd(_mm256_mul_pd(mx, dx), _mm256_mul_pd(my, dy));
        const __m256d p =
            _mm256_and_pd(_mm256_sub_pd(_mm256_mul_pd(dx, my), _mm256_mul_pd(dy, mx)), dabs);
        // max_pd(zero, v) is (0 > v) ? 0 : v, as max_sd in RayVsDiscUnbounded.
        const __m256d h =
            _mm256_max_pd(dzero, _mm256_mul_pd(_mm256_sub_pd(rad, p), _mm256_add_pd(rad, p)));
        const __m256d hit_t = _mm256_max_pd(dzero, _mm256_sub_pd(along, _mm256_sqrt_pd(h)));
        const __mmask8 miss =
            _mm256_cmp_pd_mask(along, dzero, _CMP_LT_OQ) | _mm256_cmp_pd_mask(rad, p, _CMP_LT_OQ);
        const __m256d found = _mm256_mask_mov_pd(hit_t, miss, infinity);
        _mm256_storeu_pd(pair_t + j, _mm256_mask_mov_pd(found, inside, dzero));  // inside: +0
      }
      // ... and folded into each ray's minimum in that order, as std::min (which keeps the
      // earlier of equal values: the same bits whatever the lane count).
      FoldPairs(pair_ray, pair_t, pairs, best);
      // The receivers, in snapshot order.
      if (n_heard != 0) AppendIds(heard, n_heard, q.within);
    }
  }
  if (nearby) *q.nearby_count = n_nearby;
}

}  // namespace medea::neighbour_rays
