#include "numeric/tanh_array.h"

#include "numeric/lanes.h"

namespace medea::dm {
namespace {

using namespace lanes;

constexpr std::uint64_t kOneBits = 0x3ff0000000000000;

// dm::Tanh on four lanes: every path, then the selects that pick each lane's own.
[[gnu::always_inline]] inline F64x4 Tanh4(F64x4 x) {
  const U64x4 sign = SignOf(x);
  const F64x4 ax = Abs(x);

  // |x| < kTanhSeries: the odd polynomial.
  const F64x4 z = x * x;
  const F64x4 series = x + x * (z * Horner(kTanhP, z));

  // Otherwise 1 - 2 / (e^{2|x|} + 1); lanes outside the range compute garbage here, and their
  // selects below drop it.
  const F64x4 t = 1.0 - 2.0 / (ExpNormalRange(2.0 * ax) + 1.0);
  const F64x4 from_exp = FromBits(Bits(t) | sign);

  // From kTanhSaturated on (and NaN, for which every comparison is false): +-1, or x + x.
  const F64x4 saturated = Select(Mask(x != x), x + x, FromBits(sign | kOneBits));

  F64x4 result = Select(Mask(ax < kTanhSaturated), from_exp, saturated);
  result = Select(Mask(ax < kTanhSeries), series, result);
  return Select(Mask(ax < kTanhTiny), x, result);
}

template <typename Count>
[[gnu::always_inline]] inline void TanhGroup(double* values, Count count) {
  Store(values, count, Tanh4(Load(values, count)));
}

[[gnu::always_inline]] inline void TanhArrayIn4s(double* values, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) TanhGroup(values + i, Four{});
  if (i < n) TanhGroup(values + i, n - i);
}

#if defined(MEDEA_X86_DISPATCH)
__attribute__((target("avx2"))) void TanhArrayAvx2(double* values, std::size_t n) {
  TanhArrayIn4s(values, n);
}
#endif

}  // namespace

void TanhArrayPortable(double* values, std::size_t n) { TanhArrayIn4s(values, n); }

void TanhArray(double* values, std::size_t n) {
#if defined(MEDEA_X86_DISPATCH)
  if (CpuHasAvx2()) {
    TanhArrayAvx2(values, n);
    return;
  }
#endif
  TanhArrayPortable(values, n);
}

}  // namespace medea::dm
