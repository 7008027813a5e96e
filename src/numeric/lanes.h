// Doubles four (or two) at a time: the array forms of det_math's functions (tanh_array.cpp,
// angle_arrays.cpp) and the ray tests of proximity sensing (engine/sensors.cpp).
//
// GCC and Clang vector extensions: arithmetic is element-wise IEEE (each lane exactly the scalar
// operation; -ffp-contract=off forbids fusing a multiply and an add here too), a comparison gives
// -1 or 0 per lane, and a reinterpret_cast between two vector types reinterprets the bits. A
// kernel computes every path of the scalar function in every lane and keeps each lane's own by
// bit selects, so the bits are the scalar function's whatever the lane count or instruction set.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "common/cpu_features.h"
#include "numeric/det_math_constants.h"

// The helpers are always inlined into their callers, so no vector crosses a call and GCC's note
// about the ABI of 32-byte vectors (given at the end of each file that includes this) does not
// apply.
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace medea::dm::lanes {

using F64x4 = double __attribute__((vector_size(32)));
using I64x4 = std::int64_t __attribute__((vector_size(32)));
using U64x4 = std::uint64_t __attribute__((vector_size(32)));
// Two lanes: 16-byte vectors are native on every x86-64 and ARM64 CPU.
using F64x2 = double __attribute__((vector_size(16)));
using I64x2 = std::int64_t __attribute__((vector_size(16)));

inline constexpr std::uint64_t kSignBit = 0x8000000000000000ULL;

[[gnu::always_inline]] inline U64x4 Bits(F64x4 v) { return reinterpret_cast<U64x4>(v); }
[[gnu::always_inline]] inline F64x4 FromBits(U64x4 b) { return reinterpret_cast<F64x4>(b); }
[[gnu::always_inline]] inline U64x4 Mask(I64x4 comparison) {
  return reinterpret_cast<U64x4>(comparison);
}
[[gnu::always_inline]] inline F64x4 Splat(double v) { return F64x4{v, v, v, v}; }

// mask ? a : b, lane by lane (mask lanes all ones or all zeros).
[[gnu::always_inline]] inline F64x4 Select(U64x4 mask, F64x4 a, F64x4 b) {
  return FromBits((Bits(a) & mask) | (Bits(b) & ~mask));
}
[[gnu::always_inline]] inline F64x4 Abs(F64x4 v) { return FromBits(Bits(v) & ~kSignBit); }
// The same on two lanes, with a comparison's mask as it comes.
[[gnu::always_inline]] inline F64x2 Select(I64x2 mask, F64x2 a, F64x2 b) {
  return reinterpret_cast<F64x2>((reinterpret_cast<I64x2>(a) & mask) |
                                 (reinterpret_cast<I64x2>(b) & ~mask));
}
[[gnu::always_inline]] inline F64x2 Abs(F64x2 v) {
  return reinterpret_cast<F64x2>(reinterpret_cast<I64x2>(v) & 0x7fffffffffffffff);
}
[[gnu::always_inline]] inline U64x4 SignOf(F64x4 v) { return Bits(v) & kSignBit; }

// The biased exponent field of each lane, as det_math.cpp's ExponentField.
[[gnu::always_inline]] inline I64x4 ExponentField(F64x4 v) {
  return reinterpret_cast<I64x4>((Bits(v) >> 52) & 0x7ff);
}

// det_math.cpp's Horner, lane by lane: c[0] + z*(c[1] + z*(c[2] + ...)), in this order.
template <std::size_t N>
[[gnu::always_inline]] inline F64x4 Horner(const double (&c)[N], F64x4 z) {
  F64x4 r = Splat(c[N - 1]);
  for (std::size_t i = N - 1; i-- > 0;) r = c[i] + z * r;
  return r;
}

// det_math.cpp's ExpNormalRange lane by lane: e^x as ExpReduced(x, k) * 2^k, k = round(x / ln 2),
// with the same operations in the same order. Lanes outside the normal range (|x| >= 707)
// compute garbage (k's bits wrap as unsigned integers): callers select them away.
[[gnu::always_inline]] inline F64x4 ExpNormalRange(F64x4 x) {
  const F64x4 shifted = x * kInvLn2 + kRoundShift;
  const F64x4 k = shifted - kRoundShift;
  const F64x4 hi = x - k * kLn2Hi;
  const F64x4 lo = k * kLn2Lo;
  const F64x4 r = hi - lo;
  const F64x4 p = (r * r) * Horner(kExpQ, r);
  const F64x4 reduced = 1.0 + (hi - (lo - p));
  const U64x4 k_int = Bits(shifted) - kRoundShiftBits;
  const F64x4 scale = FromBits((k_int + 1023) << 52);
  return reduced * scale;
}

[[gnu::always_inline]] inline bool Any(U64x4 mask) {
  return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
}

// Loads lanes [0, count) of four from p, zeros in the others (count <= 4).
[[gnu::always_inline]] inline F64x4 LoadPartial(const double* p, std::size_t count) {
  double tail[4] = {0.0, 0.0, 0.0, 0.0};
  std::memcpy(tail, p, count * sizeof(double));
  F64x4 v;
  std::memcpy(&v, tail, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void StorePartial(double* p, std::size_t count, F64x4 v) {
  double tail[4];
  std::memcpy(tail, &v, sizeof v);
  std::memcpy(p, tail, count * sizeof(double));
}

// A driver takes four elements at a time with fixed-size copies (Count = Four), and the last one
// to three with LoadPartial and StorePartial (Count = std::size_t).
using Four = std::integral_constant<std::size_t, 4>;

template <typename Count>
[[gnu::always_inline]] inline F64x4 Load(const double* p, Count count) {
  if constexpr (std::is_same_v<Count, Four>) {
    F64x4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
  } else {
    return LoadPartial(p, count);
  }
}
template <typename Count>
[[gnu::always_inline]] inline void Store(double* p, Count count, F64x4 v) {
  if constexpr (std::is_same_v<Count, Four>) {
    std::memcpy(p, &v, sizeof v);
  } else {
    StorePartial(p, count, v);
  }
}

// Four-lane code is also compiled with AVX2 registers where MEDEA_X86_DISPATCH is defined, and
// chosen when CpuHasAvx2() (common/cpu_features.h). AVX2 only widens the registers (AVX alone
// lacks the integer lanes); it brings no FMA, and -ffp-contract=off would forbid fusing anyway,
// so the choice changes speed, not bits.

}  // namespace medea::dm::lanes
