#include "numeric/tanh_array.h"

// The vector helpers below are always inlined into the two entry points, so no vector crosses a
// call and the ABI note GCC gives for them (it comes at the end of the file) does not apply.
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <cstdint>
#include <cstring>

#include "numeric/det_math_constants.h"

namespace medea::dm {
namespace {

// Four doubles and their bits as 64-bit integers (GCC and Clang vector extensions: arithmetic is
// element-wise IEEE, a comparison gives -1 or 0 per element, a cast between the two types
// reinterprets the bits).
using F64x4 = double __attribute__((vector_size(32)));
using I64x4 = std::int64_t __attribute__((vector_size(32)));
using U64x4 = std::uint64_t __attribute__((vector_size(32)));

constexpr std::int64_t kSignBit = static_cast<std::int64_t>(0x8000000000000000ULL);
constexpr std::int64_t kOneBits = 0x3ff0000000000000;

[[gnu::always_inline]] inline F64x4 Select(I64x4 mask, F64x4 a, F64x4 b) {
  return reinterpret_cast<F64x4>((reinterpret_cast<I64x4>(a) & mask) |
                                 (reinterpret_cast<I64x4>(b) & ~mask));
}

// det_math.cpp's Horner, lane by lane: c[0] + z*(c[1] + z*(c[2] + ...)).
template <std::size_t N>
[[gnu::always_inline]] inline F64x4 Horner(const double (&c)[N], F64x4 z) {
  F64x4 r = {c[N - 1], c[N - 1], c[N - 1], c[N - 1]};
  for (std::size_t i = N - 1; i-- > 0;) r = c[i] + z * r;
  return r;
}

// dm::Tanh on four lanes: every path, then the selects that pick each lane's own.
[[gnu::always_inline]] inline F64x4 Tanh4(F64x4 x) {
  const I64x4 bits = reinterpret_cast<I64x4>(x);
  const I64x4 sign = bits & kSignBit;
  const F64x4 ax = reinterpret_cast<F64x4>(bits & ~kSignBit);

  // |x| < kTanhSeries: the odd polynomial.
  const F64x4 z = x * x;
  const F64x4 series = x + x * (z * Horner(kTanhP, z));

  // Otherwise 1 - 2 / (e^{2|x|} + 1), with ExpNormalRange's operations: k = round(2|x| / ln 2),
  // e^{2|x| - k ln2} by ExpReduced, times 2^k built from k's bits. Lanes outside the range
  // compute garbage here, and their selects below drop it.
  const F64x4 a = 2.0 * ax;
  const F64x4 shifted = a * kInvLn2 + kRoundShift;
  const F64x4 k = shifted - kRoundShift;
  const F64x4 hi = a - k * kLn2Hi;
  const F64x4 lo = k * kLn2Lo;
  const F64x4 r = hi - lo;
  const F64x4 p = (r * r) * Horner(kExpQ, r);
  const F64x4 reduced = 1.0 + (hi - (lo - p));
  // (Unsigned: the garbage lanes' integers may be anything, and unsigned arithmetic wraps.)
  const U64x4 k_int = reinterpret_cast<U64x4>(shifted) - kRoundShiftBits;
  const F64x4 scale = reinterpret_cast<F64x4>((k_int + 1023) << 52);
  const F64x4 t = 1.0 - 2.0 / (reduced * scale + 1.0);
  const F64x4 from_exp = reinterpret_cast<F64x4>(reinterpret_cast<I64x4>(t) | sign);

  // From kTanhSaturated on (and NaN, for which every comparison is false): +-1, or x + x.
  const F64x4 saturated =
      Select(x != x, x + x, reinterpret_cast<F64x4>(sign | kOneBits));

  F64x4 result = Select(ax < kTanhSaturated, from_exp, saturated);
  result = Select(ax < kTanhSeries, series, result);
  return Select(ax < kTanhTiny, x, result);
}

[[gnu::always_inline]] inline void TanhArrayIn4s(double* values, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    F64x4 x;
    std::memcpy(&x, values + i, sizeof x);
    x = Tanh4(x);
    std::memcpy(values + i, &x, sizeof x);
  }
  if (i < n) {  // the last 1 to 3 values, with zeros in the other lanes
    double tail[4] = {0.0, 0.0, 0.0, 0.0};
    std::memcpy(tail, values + i, (n - i) * sizeof(double));
    F64x4 x;
    std::memcpy(&x, tail, sizeof x);
    x = Tanh4(x);
    std::memcpy(tail, &x, sizeof x);
    std::memcpy(values + i, tail, (n - i) * sizeof(double));
  }
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// AVX2 only widens the registers (AVX does: the integer lanes need AVX2); it brings no FMA into
// this function, and -ffp-contract=off would forbid fusing anyway.
__attribute__((target("avx2"))) void TanhArrayAvx2(double* values, std::size_t n) {
  TanhArrayIn4s(values, n);
}

bool CpuHasAvx2() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}
#endif

}  // namespace

void TanhArrayPortable(double* values, std::size_t n) { TanhArrayIn4s(values, n); }

void TanhArray(double* values, std::size_t n) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (CpuHasAvx2()) {
    TanhArrayAvx2(values, n);
    return;
  }
#endif
  TanhArrayPortable(values, n);
}

}  // namespace medea::dm
