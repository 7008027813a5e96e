#include "numeric/angle_arrays.h"

#include <limits>

#include "numeric/det_math.h"
#include "numeric/det_math_constants.h"
#include "numeric/lanes.h"

namespace medea::dm {
namespace {

using namespace lanes;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Each kernel returns the lanes it cannot do (all ones), which the driver redoes in scalar.

// WrapAngle: the lanes already in [-pi, pi) as they are; within three half-turns, one turn off
// and the same corrections in the same order. Beyond, and non-finite: scalar.
[[gnu::always_inline]] inline U64x4 WrapAngle4(F64x4 a, F64x4* out) {
  const U64x4 in_range = Mask(a >= -kPi) & Mask(a < kPi);
  const U64x4 one_turn = Mask(Abs(a) < 3.0 * kPi);
  F64x4 r = Select(Mask(a > 0.0), (a - kTwoPiHi) - kTwoPiLo, (a + kTwoPiHi) + kTwoPiLo);
  r = Select(Mask(r >= kPi), (r - kTwoPiHi) - kTwoPiLo, r);
  r = Select(Mask(r < -kPi), (r + kTwoPiHi) + kTwoPiLo, r);
  r = Select(Mask(r >= kPi) | Mask(r < -kPi), Splat(-kPi), r);
  *out = Select(in_range, a, r);
  return ~in_range & ~one_turn;
}

// KernelSin and KernelCos of det_math.cpp.
[[gnu::always_inline]] inline F64x4 KernelSin4(F64x4 x, F64x4 y) {
  const F64x4 z = x * x;
  const F64x4 v = z * x;
  return x + ((y - (0.5 * z) * y) + v * Horner(kSinS, z));
}
[[gnu::always_inline]] inline F64x4 KernelCos4(F64x4 x, F64x4 y) {
  const F64x4 z = x * x;
  const F64x4 hz = 0.5 * z;
  const F64x4 w = 1.0 - hz;
  const F64x4 tail = (z * z) * Horner(kCosC, z);
  return w + (((1.0 - w) - hz) + (tail - x * y));
}

// SinCos: |x| <= pi/4 unreduced (y0 = x, y1 = +0, quadrant 0, as the scalar code's first
// branch), the rest by the first Cody-Waite step of RemPio2Medium. Scalar: non-finite and
// |x| >= kMediumLimit, and lanes whose first step lost more than 16 bits (RemPio2Medium's
// second and third steps).
[[gnu::always_inline]] inline U64x4 SinCos4(F64x4 x, F64x4* s, F64x4* c) {
  const F64x4 ax = Abs(x);
  const U64x4 small = Mask(ax <= kPio4);
  const F64x4 shifted = x * kInvPio2 + kRoundShift;
  const F64x4 fn = shifted - kRoundShift;
  const F64x4 r = x - fn * kPio2_1;
  const F64x4 w = fn * kPio2_1t;
  const F64x4 y = r - w;
  const U64x4 refine = Mask(ExponentField(x) - ExponentField(y) > 16);
  const F64x4 y0 = Select(small, x, y);
  const F64x4 y1 = Select(small, Splat(0.0), (r - y) - w);
  // The quadrant, from the bits of the shifted sum (two's complement, as static_cast<int>(fn)).
  const U64x4 n = (Bits(shifted) - kRoundShiftBits) & ~small;
  const F64x4 ks = KernelSin4(y0, y1);
  const F64x4 kc = KernelCos4(y0, y1);
  const U64x4 odd = Mask(reinterpret_cast<I64x4>(n & 1) != 0);
  const U64x4 flip_s = (n & 2) << 62;
  const U64x4 flip_c = ((n + 1) & 2) << 62;
  const F64x4 sq = FromBits(Bits(Select(odd, kc, ks)) ^ flip_s);
  const F64x4 cq = FromBits(Bits(Select(odd, ks, kc)) ^ flip_c);
  *s = Select(Mask(ax < 0x1p-26), x, sq);
  *c = Select(Mask(ax < 0x1p-27), Splat(1.0), cq);
  return ~Mask(ax < kMediumLimit) | (~small & refine);
}

// Atan2 for finite, nonzero x and y whose exponents differ by at most 60 (the rest: scalar):
// AtanNonNegative(|y| / |x|) with its five ranges as selects (each range's quotient is one
// division of a selected numerator and denominator: x / 1.0 is x), then the quadrant.
[[gnu::always_inline]] inline U64x4 Atan2_4(F64x4 y, F64x4 x, F64x4* out) {
  const F64x4 ax = Abs(x), ay = Abs(y);
  const I64x4 k = ExponentField(ay) - ExponentField(ax);
  const U64x4 scalar = ~(Mask(ax < kInf) & Mask(ay < kInf) & Mask(ax != 0.0) & Mask(ay != 0.0)) |
                       Mask(k > 60) | Mask(k < -60);
  const F64x4 q = ay / ax;
  const U64x4 below_0 = Mask(q < 0.4375), below_1 = Mask(q < 0.6875);
  const U64x4 below_2 = Mask(q < 1.1875), below_3 = Mask(q < 2.4375);
  F64x4 num = Splat(-1.0), den = q;  // range 3: -1 / q
  num = Select(below_3, q - 1.5, num);
  den = Select(below_3, 1.0 + 1.5 * q, den);
  num = Select(below_2, q - 1.0, num);
  den = Select(below_2, q + 1.0, den);
  num = Select(below_1, 2.0 * q - 1.0, num);
  den = Select(below_1, 2.0 + q, den);
  num = Select(below_0, q, num);
  den = Select(below_0, Splat(1.0), den);
  const F64x4 t = num / den;
  const F64x4 z = t * t;
  const F64x4 p = t * (z * Horner(kAtanP, z));  // t - atan(t)
  F64x4 hi = Splat(kAtanHi[3]), lo = Splat(kAtanLo[3]);
  hi = Select(below_3, Splat(kAtanHi[2]), hi);
  lo = Select(below_3, Splat(kAtanLo[2]), lo);
  hi = Select(below_2, Splat(kAtanHi[1]), hi);
  lo = Select(below_2, Splat(kAtanLo[1]), lo);
  hi = Select(below_1, Splat(kAtanHi[0]), hi);
  lo = Select(below_1, Splat(kAtanLo[0]), lo);
  const F64x4 atan = Select(below_0, t - p, hi - ((p - lo) - t));
  // x < 0: pi - atan; then y's sign (a negation is a flip of the sign bit).
  const F64x4 r = Select(Mask(reinterpret_cast<I64x4>(SignOf(x)) != 0), kPi - (atan - kPiLo), atan);
  *out = FromBits(Bits(r) ^ SignOf(y));
  return scalar;
}

// The drivers: four elements at a time, the last one to three with zeros in the other lanes
// (which may take the scalar path; their results are not stored). Full groups are loaded and
// stored with fixed-size copies, so that only the tail pays for a variable one. (Plain
// functions, not lambdas: a lambda would not inherit the AVX2 target of its caller.)

template <typename Count>
[[gnu::always_inline]] inline void WrapAngleGroup(double* angles, Count count) {
  F64x4 r;
  const U64x4 scalar = WrapAngle4(Load(angles, count), &r);
  if (Any(scalar)) {
    for (std::size_t l = 0; l < count; ++l) {
      if (scalar[l] != 0) r[l] = WrapAngle(angles[l]);
    }
  }
  Store(angles, count, r);
}

template <typename Count>
[[gnu::always_inline]] inline void SinCosGroup(const double* x, double* s, double* c, Count count) {
  F64x4 vs, vc;
  const U64x4 scalar = SinCos4(Load(x, count), &vs, &vc);
  if (Any(scalar)) {
    for (std::size_t l = 0; l < count; ++l) {
      if (scalar[l] != 0) {
        double ls, lc;
        SinCos(x[l], &ls, &lc);
        vs[l] = ls;
        vc[l] = lc;
      }
    }
  }
  Store(s, count, vs);
  Store(c, count, vc);
}

template <typename Count>
[[gnu::always_inline]] inline void Atan2Group(const double* y, const double* x, double* out,
                                              Count count) {
  F64x4 r;
  const U64x4 scalar = Atan2_4(Load(y, count), Load(x, count), &r);
  if (Any(scalar)) {
    for (std::size_t l = 0; l < count; ++l) {
      if (scalar[l] != 0) r[l] = Atan2(y[l], x[l]);
    }
  }
  Store(out, count, r);
}

[[gnu::always_inline]] inline void WrapAngleIn4s(double* angles, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) WrapAngleGroup(angles + i, Four{});
  if (i < n) WrapAngleGroup(angles + i, n - i);
}

[[gnu::always_inline]] inline void SinCosIn4s(const double* x, double* s, double* c, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) SinCosGroup(x + i, s + i, c + i, Four{});
  if (i < n) SinCosGroup(x + i, s + i, c + i, n - i);
}

[[gnu::always_inline]] inline void Atan2In4s(const double* y, const double* x, double* out,
                                             std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) Atan2Group(y + i, x + i, out + i, Four{});
  if (i < n) Atan2Group(y + i, x + i, out + i, n - i);
}

#if defined(MEDEA_X86_DISPATCH)
__attribute__((target("avx2"))) void WrapAngleAvx2(double* angles, std::size_t n) {
  WrapAngleIn4s(angles, n);
}
__attribute__((target("avx2"))) void SinCosAvx2(const double* x, double* s, double* c,
                                                std::size_t n) {
  SinCosIn4s(x, s, c, n);
}
__attribute__((target("avx2"))) void Atan2Avx2(const double* y, const double* x, double* out,
                                               std::size_t n) {
  Atan2In4s(y, x, out, n);
}
#endif

}  // namespace

void WrapAngleArrayPortable(double* angles, std::size_t n) { WrapAngleIn4s(angles, n); }
void SinCosArrayPortable(const double* x, double* s, double* c, std::size_t n) {
  SinCosIn4s(x, s, c, n);
}
void Atan2ArrayPortable(const double* y, const double* x, double* out, std::size_t n) {
  Atan2In4s(y, x, out, n);
}

void WrapAngleArray(double* angles, std::size_t n) {
#if defined(MEDEA_X86_DISPATCH)
  if (CpuHasAvx2()) return WrapAngleAvx2(angles, n);
#endif
  WrapAngleArrayPortable(angles, n);
}

void SinCosArray(const double* x, double* s, double* c, std::size_t n) {
#if defined(MEDEA_X86_DISPATCH)
  if (CpuHasAvx2()) return SinCosAvx2(x, s, c, n);
#endif
  SinCosArrayPortable(x, s, c, n);
}

void Atan2Array(const double* y, const double* x, double* out, std::size_t n) {
#if defined(MEDEA_X86_DISPATCH)
  if (CpuHasAvx2()) return Atan2Avx2(y, x, out, n);
#endif
  Atan2ArrayPortable(y, x, out, n);
}

}  // namespace medea::dm
