// The 16-lane (AVX-512) form of neighbour_rays::CastAtRuns, written with intrinsics: internal to
// sensors.cpp, which calls it only on x86-64 CPUs that have AVX-512 F, VL, BW and DQ (asked at
// run time; nothing else in the program is compiled for AVX-512).
//
// It makes exactly the decisions of CastAtRuns<W> (neighbour_rays.h): the same single-precision
// filter operations per lane, in the same order (separate multiplies and adds: no FMA, which
// would round differently), with the comparisons into mask registers instead of vectors of
// lanes; then the same exact double-precision ray tests, folded per ray in snapshot order. So
// its readings and radio receivers are bit for bit those of the 4- and 8-lane kernels
// (tests/sensors_test.cpp checks every lane count against a brute-force cast).
//
// Why intrinsics: instantiating the generic template with 16 lanes was no faster than 8 lanes;
// its comparisons produce vectors of lanes and its left-packing runs four lanes at a time
// through a lookup table. Here a comparison is one mask, a mask combination is one instruction,
// and the left-packing of 16 lanes is one compress (register form: vpcompressd to memory is slow
// on Intel) and a popcount.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/neighbour_rays.h"

#define MEDEA_AVX512_TARGET \
  __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,bmi,bmi2,popcnt")))

namespace medea::neighbour_rays {

// REQUIRES: the CPU has AVX-512 F, VL, BW, DQ, BMI2 and POPCNT; the snapshot pads its float and
// id arrays by at least 16 entries.
MEDEA_AVX512_TARGET inline void CastAtRuns16(const Query& q, const Run* runs,
                                             std::size_t run_count) {
  constexpr std::uint32_t W = 16;
  static_assert(NeighbourSnapshot::kPadding >= W);
  const NeighbourSnapshot& snapshot = *q.snapshot;
  const double* xs = snapshot.xs();
  const double* ys = snapshot.ys();
  const RobotId* ids = snapshot.ids();
  const float* fxs = snapshot.xs_float();
  const float* fys = snapshot.ys_float();
  // The same single-precision bounds as CastAtRuns<W>, computed the same way.
  const __m512 reach2 = _mm512_set1_ps(q.reach_f * q.reach_f);
  const __m512 contact2 = _mm512_set1_ps(q.contact_f * q.contact_f);
  const __m512 t = _mm512_set1_ps(q.strip_f);
  const __m512 td = _mm512_set1_ps(q.strip_f * 1.41421356f * 1.0001f);
  const __m512 zero = _mm512_setzero_ps();
  const __m512 px = _mm512_set1_ps(static_cast<float>(q.p.x));
  const __m512 py = _mm512_set1_ps(static_cast<float>(q.p.y));
  const __m512 vc = _mm512_set1_ps(static_cast<float>(q.c));
  const __m512 vs = _mm512_set1_ps(static_cast<float>(q.s));
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i ray_bits = _mm512_set1_epi32(255);
  // Per line, the ray bits for an along coordinate of either sign (see CastAtRuns<W>).
  const __m512i r0 = _mm512_set1_epi32(1), r4 = _mm512_set1_epi32(16);
  const __m512i r1 = _mm512_set1_epi32(2), r5 = _mm512_set1_epi32(32);
  const __m512i r2 = _mm512_set1_epi32(4), r6 = _mm512_set1_epi32(64);
  const __m512i r3 = _mm512_set1_epi32(8), r7 = _mm512_set1_epi32(128);
  const __m512d ppx = _mm512_set1_pd(q.p.x), ppy = _mm512_set1_pd(q.p.y);
  const __m512d exact_radio2 = _mm512_set1_pd(q.radio2);
  const bool radio = q.within != nullptr;
  double* best = q.best;

  alignas(64) std::uint32_t passing[kMaxChunk + W];
  alignas(64) std::uint32_t rays_of[kMaxChunk + W];  // by index - chunk
  alignas(64) RobotId heard[kMaxChunk + W];
  for (std::size_t r = 0; r < run_count; ++r) {
    for (std::uint32_t chunk = runs[r].begin; chunk < runs[r].end; chunk += kMaxChunk) {
      const std::uint32_t chunk_end = std::min(runs[r].end, chunk + kMaxChunk);
      // The chunk's lanes that are candidates (1 to 64 of them), the robot itself excluded: one
      // 64-bit mask per chunk, shifted per block (scalar work, off the vector ports).
      std::uint64_t valid_chunk = _bzhi_u64(~std::uint64_t{0}, chunk_end - chunk);
      const std::uint32_t self_offset = q.self_slot - chunk;  // wraps when before the chunk
      valid_chunk &= ~(self_offset < kMaxChunk ? std::uint64_t{1} << self_offset : 0);
      std::uint32_t n = 0, n_heard = 0;
      // Pass 1: filter 16 at a time (the snapshot pads the float arrays, so the reads past the
      // chunk are safe; those lanes are masked out).
      for (std::uint32_t i = chunk; i < chunk_end; i += W) {
        const __mmask16 valid = static_cast<__mmask16>(valid_chunk >> (i - chunk));
        const __m512 fx = _mm512_loadu_ps(fxs + i), fy = _mm512_loadu_ps(fys + i);
        const __m512 dx = _mm512_sub_ps(fx, px), dy = _mm512_sub_ps(fy, py);
        const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
        // Bearing in the robot's frame: x along the heading, y to its left.
        const __m512 x = _mm512_add_ps(_mm512_mul_ps(dx, vc), _mm512_mul_ps(dy, vs));
        const __m512 y = _mm512_sub_ps(_mm512_mul_ps(dy, vc), _mm512_mul_ps(dx, vs));
        const __m512 m = _mm512_sub_ps(x, y), s = _mm512_add_ps(x, y);
        const __mmask16 on_0_4 = _mm512_cmp_ps_mask(_mm512_abs_ps(y), t, _CMP_LE_OQ);
        const __mmask16 on_2_6 = _mm512_cmp_ps_mask(_mm512_abs_ps(x), t, _CMP_LE_OQ);
        const __mmask16 on_1_5 = _mm512_cmp_ps_mask(_mm512_abs_ps(m), td, _CMP_LE_OQ);
        const __mmask16 on_3_7 = _mm512_cmp_ps_mask(_mm512_abs_ps(s), td, _CMP_LE_OQ);
        const __mmask16 x_ge = _mm512_cmp_ps_mask(x, zero, _CMP_GE_OQ);
        const __mmask16 s_ge = _mm512_cmp_ps_mask(s, zero, _CMP_GE_OQ);
        const __mmask16 y_ge = _mm512_cmp_ps_mask(y, zero, _CMP_GE_OQ);
        const __mmask16 m_le = _mm512_cmp_ps_mask(m, zero, _CMP_LE_OQ);
        const __mmask16 contact = _mm512_cmp_ps_mask(d2, contact2, _CMP_LT_OQ);
        // Of a line's two rays, the one on the disc's side; every ray when in contact.
        __m512i rays = _mm512_maskz_mov_epi32(contact, ray_bits);
        rays = _mm512_mask_or_epi32(rays, on_0_4, rays, _mm512_mask_blend_epi32(x_ge, r4, r0));
        rays = _mm512_mask_or_epi32(rays, on_1_5, rays, _mm512_mask_blend_epi32(s_ge, r5, r1));
        rays = _mm512_mask_or_epi32(rays, on_2_6, rays, _mm512_mask_blend_epi32(y_ge, r6, r2));
        rays = _mm512_mask_or_epi32(rays, on_3_7, rays, _mm512_mask_blend_epi32(m_le, r7, r3));
        const __mmask16 near = _mm512_mask_cmp_ps_mask(valid, d2, reach2, _CMP_LE_OQ);
        const __mmask16 named = _mm512_mask_test_epi32_mask(near, rays, rays);
        _mm512_store_si512(rays_of + (i - chunk), rays);
        const __m512i index = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(i)), iota);
        _mm512_storeu_si512(passing + n, _mm512_maskz_compress_epi32(named, index));
        n += static_cast<std::uint32_t>(_mm_popcnt_u32(named));
        if (radio) {
          // The exact radio test itself, 8 doubles at a time: dx * dx + dy * dy <= radio2 with
          // the operations of the scalar test, so the same decisions. The double arrays are not
          // padded; masked loads do not read (or fault on) the lanes they leave out.
          const __mmask8 lo = static_cast<__mmask8>(valid), hi = static_cast<__mmask8>(valid >> 8);
          const __m512d dx0 = _mm512_sub_pd(_mm512_maskz_loadu_pd(lo, xs + i), ppx);
          const __m512d dy0 = _mm512_sub_pd(_mm512_maskz_loadu_pd(lo, ys + i), ppy);
          const __m512d dx1 = _mm512_sub_pd(_mm512_maskz_loadu_pd(hi, xs + i + 8), ppx);
          const __m512d dy1 = _mm512_sub_pd(_mm512_maskz_loadu_pd(hi, ys + i + 8), ppy);
          const __m512d e0 = _mm512_add_pd(_mm512_mul_pd(dx0, dx0), _mm512_mul_pd(dy0, dy0));
          const __m512d e1 = _mm512_add_pd(_mm512_mul_pd(dx1, dx1), _mm512_mul_pd(dy1, dy1));
          const __mmask16 hears = _mm512_kunpackb(_mm512_mask_cmp_pd_mask(hi, e1, exact_radio2, _CMP_LE_OQ),
                                                  _mm512_mask_cmp_pd_mask(lo, e0, exact_radio2, _CMP_LE_OQ));
          const __m512i id = _mm512_loadu_si512(ids + i);
          _mm512_storeu_si512(heard + n_heard, _mm512_maskz_compress_epi32(hears, id));
          n_heard += static_cast<std::uint32_t>(_mm_popcnt_u32(hears));
        }
      }
      // Pass 2: exact ray tests for the rays named.
      for (std::uint32_t j = 0; j < n; ++j) {
        const std::uint32_t i = passing[j];
        const Vec2 centre{xs[i], ys[i]};
        std::uint32_t rays = rays_of[i - chunk];
        do {
          const int k = __builtin_ctz(rays);
          rays &= rays - 1;
          best[k] = std::min(best[k], RayVsDiscUnbounded(q.origins[k], q.dirs[k], centre, q.radius));
        } while (rays != 0);
      }
      // The receivers, in snapshot order.
      if (n_heard != 0) q.within->insert(q.within->end(), heard, heard + n_heard);
    }
  }
}

}  // namespace medea::neighbour_rays
