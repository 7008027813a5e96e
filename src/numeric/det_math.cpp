// Deterministic transcendental functions.
//
// Why the bits are the same everywhere: every function below is a fixed sequence of IEEE 754
// double additions, multiplications and divisions (each correctly rounded, in round-to-nearest),
// plus exact operations (fabs, comparisons, bit manipulation, integer arithmetic). The project
// compiles with -ffp-contract=off and without fast-math, so the compiler may neither fuse a*b+c
// nor reassociate; no libm routine, no FMA, no long double and no run-time CPU dispatch is
// involved. Rounding to an integer uses the 1.5*2^52 shift trick, which only relies on the
// default rounding mode.
//
// Accuracy (measured by tests/numeric_math_test.cpp against long double references): max error
// 0.85 ulp for Exp, Log, Sin and Cos, 1.4 ulp for Tanh (just above |x| = 0.55, where it switches
// to Exp) and 1.5 ulp for Atan2, over the whole double range: Sin and Cos use Cody-Waite
// reduction up to 1.6e6 (three pieces near multiples of pi/2) and exact Payne-Hanek beyond. Methods:
// the classic fdlibm designs (argument reduction, then an odd/even polynomial in the reduced
// argument with a compensated final sum), with our own near-minimax coefficients (Chebyshev fits
// computed in 80-digit arithmetic). Changing any constant or the order of any operation changes
// output bits and therefore the determinism contract: the pinned values in the tests will fail.
#include "numeric/det_math.h"
#include "numeric/det_math_constants.h"

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace medea::dm {
namespace {

using u128 = unsigned __int128;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
static_assert(kPi == 0x1.921fb54442d18p+1);  // the kPiLo, kTwoPiLo tails are for this value

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }
double FromBits(std::uint64_t b) { return std::bit_cast<double>(b); }

// Biased exponent field (0 for zero and subnormals).
int ExponentField(double x) { return static_cast<int>((Bits(x) >> 52) & 0x7ff); }

// 2^e for e in the normal range [-1022, 1023], built exactly from bits.
double Pow2(int e) { return FromBits(static_cast<std::uint64_t>(e + 1023) << 52); }

// Nearest integer (ties to even) for |x| < 2^51: adding 1.5*2^52 pushes the fraction bits out of
// the significand, so the hardware's round-to-nearest does the rounding.
double RoundToInt(double x) { return (x + kRoundShift) - kRoundShift; }

// c[0] + z*(c[1] + z*(c[2] + ...)), always in this order.
template <std::size_t N>
double Horner(const double (&c)[N], double z) {
  double r = c[N - 1];
  for (std::size_t i = N - 1; i-- > 0;) r = c[i] + z * r;
  return r;
}

// (2 atanh(s) - 2s) / (s z) with z = s^2, on z <= (3 - 2 sqrt 2)^2, fit error 3.1e-16 (the term is
// multiplied by s z <= 0.005 before it reaches the result).
constexpr double kLogR[] = {
    0x1.5555555555558p-1, 0x1.99999999952e2p-2, 0x1.2492492df148dp-2, 0x1.c71c62e5800a1p-3,
    0x1.7462b4ab2ef6bp-3, 0x1.39fe606542ddep-3, 0x1.2b584aae78a57p-3,
};

// Bits of 2/pi: word 0 holds the (zero) integer part, word j >= 1 bits 64(j-1)+1 .. 64j after
// the binary point. 1216 fraction bits cover every double exponent with a 192-bit window.
constexpr std::uint64_t kTwoOverPi[20] = {
    0x0000000000000000, 0xa2f9836e4e441529, 0xfc2757d1f534ddc0, 0xdb6295993c439041,
    0xfe5163abdebbc561, 0xb7246e3a424dd2e0, 0x06492eea09d1921c, 0xfe1deb1cb129a73e,
    0xe88235f52ebb4484, 0xe99c7026b45f7e41, 0x3991d639835339f4, 0x9c845f8bbdf9283b,
    0x1ff897ffde05980f, 0xef2f118b5a0a6d1f, 0x6d367ecf27cb09b7, 0x4f463f669e5fea2d,
    0x7527bac7ebe5f17b, 0x3d0739f78a5292ea, 0x6bfb5fb11f8d5d08, 0x56033046fc7b6bab,
};
// round(pi/2 * 2^127).
constexpr u128 kPio2Fixed = (static_cast<u128>(0xc90fdaa22168c234) << 64) | 0xc4c6628b80dc1cd1;

// Cody-Waite: x = n pi/2 + (y0 + y1), |x| < kMediumLimit. The second and third pieces are only
// used when the first result has lost more than 16 (49) bits to cancellation, i.e. near a
// multiple of pi/2, so the reduced argument keeps its relative accuracy even there.
int RemPio2Medium(double x, double* y0, double* y1) {
  const double fn = RoundToInt(x * kInvPio2);
  double r = x - fn * kPio2_1;  // exact (Sterbenz)
  double w = fn * kPio2_1t;
  double y = r - w;
  const int ex = ExponentField(x);
  if (ex - ExponentField(y) > 16) {
    double t = r;
    w = fn * kPio2_2;
    r = t - w;
    w = fn * kPio2_2t - ((t - r) - w);
    y = r - w;
    if (ex - ExponentField(y) > 49) {
      t = r;
      w = fn * kPio2_3;
      r = t - w;
      w = fn * kPio2_3t - ((t - r) - w);
      y = r - w;
    }
  }
  *y0 = y;
  *y1 = (r - y) - w;
  return static_cast<int>(fn);
}

// Payne-Hanek for finite |x| >= kMediumLimit, exact integer arithmetic: with |x| = m 2^e, only a
// 192-bit window of 2/pi matters modulo 4 (earlier bits give multiples of 4, later bits less than
// 2^-137). Returns n mod 4.
int RemPio2Large(double x, double* y0, double* y1) {
  const std::uint64_t b = Bits(x);
  const int e = static_cast<int>((b >> 52) & 0x7ff) - 1075;
  const std::uint64_t m = (b & 0x000fffffffffffffULL) | (1ULL << 52);
  // The window starts at the bit of weight 2^-(e-1), i.e. global bit e + 62 of kTwoOverPi.
  const int start = e + 62;
  const int q = start >> 6;
  const int sh = start & 63;
  auto word = [&](int j) {
    return sh == 0 ? kTwoOverPi[q + j]
                   : (kTwoOverPi[q + j] << sh) | (kTwoOverPi[q + j + 1] >> (64 - sh));
  };
  const std::uint64_t w0 = word(0), w1 = word(1), w2 = word(2);
  // P = m * W; |x| * 2/pi = P / 2^190 (mod 4).
  const u128 p2 = static_cast<u128>(m) * w2;
  const u128 p1 = static_cast<u128>(m) * w1;
  const u128 p0 = static_cast<u128>(m) * w0;
  const std::uint64_t l0 = static_cast<std::uint64_t>(p2);
  u128 acc = (p2 >> 64) + static_cast<std::uint64_t>(p1);
  const std::uint64_t l1 = static_cast<std::uint64_t>(acc);
  acc = (acc >> 64) + (p1 >> 64) + static_cast<std::uint64_t>(p0);
  const std::uint64_t l2 = static_cast<std::uint64_t>(acc);
  int n = static_cast<int>(l2 >> 62);
  // Fraction in [0, 1) as a 128-bit fixed-point number.
  u128 f = (static_cast<u128>(l2 & ((1ULL << 62) - 1)) << 66) | (static_cast<u128>(l1) << 2) |
           (l0 >> 62);
  bool negative = false;
  if (f >> 127) {  // fraction >= 1/2: round to the next quadrant, remainder negative
    n += 1;
    f = -f;
    negative = true;
  }
  // r = f * pi/2, high half of a 128 x 128 product: R / 2^127.
  const u128 fh = f >> 64, fl = static_cast<std::uint64_t>(f);
  const u128 kh = kPio2Fixed >> 64, kl = static_cast<std::uint64_t>(kPio2Fixed);
  const u128 hl = fh * kl, lh = fl * kh, ll = fl * kl;
  const u128 mid = (ll >> 64) + static_cast<std::uint64_t>(hl) + static_cast<std::uint64_t>(lh);
  const u128 rr = fh * kh + (hl >> 64) + (lh >> 64) + (mid >> 64);
  double hi = 0.0, lo = 0.0;
  if (rr != 0) {
    const std::uint64_t top = static_cast<std::uint64_t>(rr >> 64);
    const int lz = top != 0 ? std::countl_zero(top)
                            : 64 + std::countl_zero(static_cast<std::uint64_t>(rr));
    const u128 rn = rr << lz;
    hi = static_cast<double>(static_cast<std::uint64_t>(rn >> 75)) * Pow2(75 - 127 - lz);
    lo = static_cast<double>(static_cast<std::uint64_t>(rn >> 11)) * Pow2(11 - 127 - lz);
    const double s = hi + lo;
    lo = lo - (s - hi);
    hi = s;
  }
  if (negative) {
    hi = -hi;
    lo = -lo;
  }
  if (x < 0) {
    hi = -hi;
    lo = -lo;
    n = -n;
  }
  *y0 = hi;
  *y1 = lo;
  return n & 3;
}

// x = n pi/2 + (y0 + y1) with |y0| <= ~pi/4; only n mod 4 is meaningful. REQUIRES: x finite.
int RemPio2(double x, double* y0, double* y1) {
  if (std::fabs(x) < kMediumLimit) return RemPio2Medium(x, y0, y1);
  return RemPio2Large(x, y0, y1);
}

// sin(x + y) for |x| <= ~pi/4, |y| <= ulp(x)/2: cos(x) ~ 1 - z/2 is enough for the tail.
double KernelSin(double x, double y) {
  const double z = x * x;
  const double v = z * x;
  return x + ((y - (0.5 * z) * y) + v * Horner(kSinS, z));
}

// cos(x + y): 1 - z/2 is rounded and its rounding error recovered exactly, because z/2 is up to
// 0.31 and would otherwise cost most of an ulp.
double KernelCos(double x, double y) {
  const double z = x * x;
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double tail = (z * z) * Horner(kCosC, z);
  return w + (((1.0 - w) - hz) + (tail - x * y));
}

// atan(x) for x >= 0 (including +inf): atan(x) = atan(c) + atan((x - c) / (1 + x c)) with c in
// {0, 1/2, 1, 3/2, inf} leaves |t| <= 7/16 for the polynomial. x - c is exact in each range.
double AtanNonNegative(double x) {
  int id;
  double t;
  if (x < 0.4375) {
    id = -1;
    t = x;
  } else if (x < 0.6875) {
    id = 0;
    t = (2.0 * x - 1.0) / (2.0 + x);
  } else if (x < 1.1875) {
    id = 1;
    t = (x - 1.0) / (x + 1.0);
  } else if (x < 2.4375) {
    id = 2;
    t = (x - 1.5) / (1.0 + 1.5 * x);
  } else {
    id = 3;
    t = -1.0 / x;
  }
  const double z = t * t;
  const double q = t * (z * Horner(kAtanP, z));  // t - atan(t)
  if (id < 0) return t - q;
  return kAtanHi[id] - ((q - kAtanLo[id]) - t);
}

// e^(x - k ln2) with k = round(x / ln2), in [1/sqrt 2, sqrt 2].
double ExpReduced(double x, double k) {
  const double hi = x - k * kLn2Hi;  // exact: k * kLn2Hi has at most 43 bits, Sterbenz
  const double lo = k * kLn2Lo;
  const double r = hi - lo;
  // e^r = 1 + r + r^2 Q(r); the small lo is folded in before the large terms meet.
  const double p = (r * r) * Horner(kExpQ, r);
  return 1.0 + (hi - (lo - p));
}

// e^x where k = round(x / ln2) is a normal exponent, [-1021, 1023] (|x| < 707): Exp without its
// range checks, for callers that know their range (Tanh).
double ExpNormalRange(double x) {
  const double k = RoundToInt(x * kInvLn2);
  return ExpReduced(x, k) * Pow2(static_cast<int>(k));
}

}  // namespace

double Exp(double x) {
  // Outside (-746, 709.79) the result is 0 or inf; inside, the scaling below handles overflow
  // and gradual underflow by itself.
  if (!(std::fabs(x) < 709.79)) {
    if (x != x) return x + x;
    if (x > 0) return kInf;
    if (x < -746.0) return 0.0;
  }
  const double k = RoundToInt(x * kInvLn2);
  const double y = ExpReduced(x, k);
  const int ki = static_cast<int>(k);
  if (ki >= -1021 && ki <= 1023) return y * Pow2(ki);
  if (ki > 1023) return (y * 2.0) * Pow2(1023);
  // Subnormal result: the first product is exact, the second rounds once.
  return (y * Pow2(ki + 1000)) * Pow2(-1000);
}

double Log(double x) {
  std::uint64_t b = Bits(x);
  int k = 0;
  if (b >= 0x7ff0000000000000ULL || b < 0x0010000000000000ULL) {
    if (x != x) return x + x;
    if (x == 0) return -kInf;
    if (x < 0) return kNaN;
    if (x == kInf) return x;
    x *= 0x1p54;  // subnormal: scale into the normal range (exact)
    b = Bits(x);
    k = -54;
  }
  k += static_cast<int>(b >> 52) - 1023;
  std::uint64_t mant = b & 0x000fffffffffffffULL;
  // Mantissa in [sqrt(2)/2, sqrt(2)) keeps |f| small on both sides of 1.
  if (mant > 0x6a09e667f3bcdULL) {
    mant |= 0x3fe0000000000000ULL;
    k += 1;
  } else {
    mant |= 0x3ff0000000000000ULL;
  }
  const double f = FromBits(mant) - 1.0;  // exact
  // log(1 + f) = 2 atanh(s), s = f / (2 + f), rewritten around f - f^2/2 so that the only
  // rounding of size ulp(result) is the last one.
  const double s = f / (2.0 + f);
  const double z = s * s;
  const double rz = z * Horner(kLogR, z);
  const double hfsq = 0.5 * f * f;
  const double dk = static_cast<double>(k);
  return dk * kLn2Hi - ((hfsq - (s * (hfsq + rz) + dk * kLn2Lo)) - f);
}

double Tanh(double x) {
  const double ax = std::fabs(x);
  if (ax < kTanhSeries) {
    if (ax < kTanhTiny) return x;  // x^3/3 is below half an ulp; keeps the sign of -0
    const double z = x * x;
    return x + x * (z * Horner(kTanhP, z));
  }
  // From 22 on, tanh rounds to 1.
  if (!(ax < kTanhSaturated)) return x != x ? x + x : (x < 0 ? -1.0 : 1.0);
  // tanh >= 1/2 here, so 1 - 2/(e^{2x} + 1) loses nothing to cancellation. The result is
  // positive, so x's sign bit is its sign.
  const double t = 1.0 - 2.0 / (ExpNormalRange(2.0 * ax) + 1.0);
  return FromBits(Bits(t) | (Bits(x) & 0x8000000000000000ULL));
}

double Sin(double x) {
  const double ax = std::fabs(x);
  if (ax <= kPio4) {
    if (ax < 0x1p-26) return x;  // x^3/6 is below half an ulp; keeps -0 and subnormals
    return KernelSin(x, 0.0);
  }
  if (!(ax < kInf)) return x - x;  // inf or NaN -> NaN
  double y0, y1;
  switch (RemPio2(x, &y0, &y1) & 3) {
    case 0: return KernelSin(y0, y1);
    case 1: return KernelCos(y0, y1);
    case 2: return -KernelSin(y0, y1);
    default: return -KernelCos(y0, y1);
  }
}

double Cos(double x) {
  const double ax = std::fabs(x);
  if (ax <= kPio4) {
    if (ax < 0x1p-27) return 1.0;
    return KernelCos(x, 0.0);
  }
  if (!(ax < kInf)) return x - x;
  double y0, y1;
  switch (RemPio2(x, &y0, &y1) & 3) {
    case 0: return KernelCos(y0, y1);
    case 1: return -KernelSin(y0, y1);
    case 2: return -KernelCos(y0, y1);
    default: return KernelSin(y0, y1);
  }
}

void SinCos(double x, double* s, double* c) {
  // Same branches as Sin and Cos, so SinCos(x) is bit-identical to (Sin(x), Cos(x)).
  const double ax = std::fabs(x);
  if (ax <= kPio4) {
    *s = ax < 0x1p-26 ? x : KernelSin(x, 0.0);
    *c = ax < 0x1p-27 ? 1.0 : KernelCos(x, 0.0);
    return;
  }
  if (!(ax < kInf)) {
    *s = *c = x - x;
    return;
  }
  double y0, y1;
  const int n = RemPio2(x, &y0, &y1) & 3;
  const double ks = KernelSin(y0, y1);
  const double kc = KernelCos(y0, y1);
  switch (n) {
    case 0: *s = ks; *c = kc; break;
    case 1: *s = kc; *c = -ks; break;
    case 2: *s = -ks; *c = -kc; break;
    default: *s = -kc; *c = ks; break;
  }
}

double Atan2(double y, double x) {
  if (x != x || y != y) return x + y;
  const bool xneg = std::signbit(x);
  const bool yneg = std::signbit(y);
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  // Special cases follow C99 Annex F (the same table as std::atan2).
  if (ay == 0) return xneg ? (yneg ? -kPi : kPi) : y;
  if (ax == 0) return yneg ? -kPio2Hi : kPio2Hi;
  if (ax == kInf) {
    if (ay == kInf) return xneg ? (yneg ? -k3Pio4 : k3Pio4) : (yneg ? -kPio4 : kPio4);
    return xneg ? (yneg ? -kPi : kPi) : (yneg ? -0.0 : 0.0);
  }
  if (ay == kInf) return yneg ? -kPio2Hi : kPio2Hi;
  // Far from the axes the quotient could overflow; the result there is pi/2 or pi to within
  // far less than half an ulp.
  const int k = ExponentField(ay) - ExponentField(ax);
  double z;
  if (k > 60) {
    return yneg ? -kPio2Hi : kPio2Hi;
  } else if (xneg && k < -60) {
    z = 0.0;
  } else {
    z = AtanNonNegative(ay / ax);
  }
  if (!xneg) return yneg ? -z : z;
  const double r = kPi - (z - kPiLo);
  return yneg ? -r : r;
}

double WrapAngle(double a) {
  if (a >= -kPi && a < kPi) return a;
  if (!(std::fabs(a) < kInf)) return a - a;
  double r;
  if (std::fabs(a) < 3.0 * kPi) {
    // One turn: a -/+ kTwoPiHi is exact (Sterbenz), leaving one rounding.
    r = a > 0 ? (a - kTwoPiHi) - kTwoPiLo : (a + kTwoPiHi) + kTwoPiLo;
  } else {
    double y0, y1;
    int q = RemPio2(a, &y0, &y1) & 3;
    if (q == 3) q = -1;
    if (q == 2 && y0 > 0) q = -2;  // pick the side of pi that keeps r inside [-pi, pi]
    const double dq = static_cast<double>(q);
    r = dq * kPio2Hi + (y0 + (y1 + dq * kPio2Lo));
  }
  if (r >= kPi) r = (r - kTwoPiHi) - kTwoPiLo;
  if (r < -kPi) r = (r + kTwoPiHi) + kTwoPiLo;
  // Within an ulp of +-pi rounding can land on the wrong side; the angle is pi either way.
  if (r >= kPi || r < -kPi) r = -kPi;
  return r;
}

}  // namespace medea::dm
