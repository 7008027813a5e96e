// dm:: functions against long double std:: references (80-bit on x86-64, so the reference error
// is ~2^-11 ulp of a double), special values, and pinned output bits.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "numeric/det_math.h"
#include "numeric/random_stream.h"
#include "numeric/angle_arrays.h"
#include "numeric/tanh_array.h"

namespace medea {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr long double kPiL = 3.141592653589793238462643383279502884L;

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// |got - ref| in units of the spacing of doubles at ref.
double UlpError(double got, long double ref) {
  const double r = std::fabs(static_cast<double>(ref));
  double ulp = r == 0 ? std::numeric_limits<double>::denorm_min()
                      : std::nextafter(r, kInf) - r;
  if (std::isinf(ulp)) ulp = r - std::nextafter(r, 0.0);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

// Largest error seen, and where, so a failure names the worst input.
struct MaxError {
  double ulp = 0;
  double at = 0;
  void Add(double x, double got, long double ref) {
    const double e = UlpError(got, ref);
    if (!(e <= ulp)) {  // also catches NaN
      ulp = e;
      at = x;
    }
  }
};

// Fixed-seed random doubles with a random binary exponent in [lo_exp, hi_exp).
double RandomScaled(RandomStream& rs, int lo_exp, int hi_exp) {
  const double mant = 1.0 + rs.Uniform01();
  return std::ldexp(mant, lo_exp + static_cast<int>(rs.Below(hi_exp - lo_exp)));
}

TEST_CASE("Exp is within 1 ulp over [-745, 709.7]", "[det_math]") {
  MaxError err;
  for (int i = 0; i <= 1000000; ++i) {
    const double x = -745.0 + 1454.7 * i / 1000000;
    err.Add(x, dm::Exp(x), std::exp(static_cast<long double>(x)));
  }
  for (int i = 0; i <= 200000; ++i) {
    const double x = -1.0 + 2.0 * i / 200000;
    err.Add(x, dm::Exp(x), std::exp(static_cast<long double>(x)));
  }
  RandomStream rs(1, RandomPurpose::kEnvironment, 1);
  for (int i = 0; i < 200000; ++i) {
    const double x = (rs.Coin() ? 1 : -1) * RandomScaled(rs, -60, 9);
    if (x > 709.7) continue;
    err.Add(x, dm::Exp(x), std::exp(static_cast<long double>(x)));
  }
  INFO("max " << err.ulp << " ulp at " << err.at);
  CHECK(err.ulp < 1.0);
}

TEST_CASE("Log is within 1 ulp over the normal and subnormal range", "[det_math]") {
  MaxError err;
  for (int i = 0; i <= 500000; ++i) {
    const double x = 0.5 + 1.5 * i / 500000;
    err.Add(x, dm::Log(x), std::log(static_cast<long double>(x)));
  }
  RandomStream rs(1, RandomPurpose::kEnvironment, 2);
  for (int i = 0; i < 500000; ++i) {
    const double x = RandomScaled(rs, -1074, 1024);
    err.Add(x, dm::Log(x), std::log(static_cast<long double>(x)));
  }
  for (int i = 0; i < 100000; ++i) {  // within a few ulp of 1, where log(x) ~ x - 1
    const double x = 1.0 + (static_cast<double>(i) - 50000) * 0x1p-52;
    err.Add(x, dm::Log(x), std::log(static_cast<long double>(x)));
  }
  INFO("max " << err.ulp << " ulp at " << err.at);
  CHECK(err.ulp < 1.0);
}

TEST_CASE("Tanh is within 2 ulp over [-30, 30]", "[det_math]") {
  MaxError err;
  for (int i = 0; i <= 1000000; ++i) {
    const double x = -30.0 + 60.0 * i / 1000000;
    err.Add(x, dm::Tanh(x), std::tanh(static_cast<long double>(x)));
  }
  for (int i = 0; i <= 500000; ++i) {
    const double x = -1.0 + 2.0 * i / 500000;
    err.Add(x, dm::Tanh(x), std::tanh(static_cast<long double>(x)));
  }
  RandomStream rs(1, RandomPurpose::kEnvironment, 3);
  for (int i = 0; i < 200000; ++i) {
    const double x = (rs.Coin() ? 1 : -1) * RandomScaled(rs, -1074, 5);
    err.Add(x, dm::Tanh(x), std::tanh(static_cast<long double>(x)));
  }
  INFO("max " << err.ulp << " ulp at " << err.at);
  CHECK(err.ulp < 2.0);
}

TEST_CASE("TanhArray gives Tanh's bits, element by element, in both forms", "[det_math]") {
  // Every branch of Tanh and its borders, special values, and random magnitudes; an odd count,
  // so the last call also covers the partial tail of four lanes.
  const double dmin = std::numeric_limits<double>::denorm_min();
  std::vector<double> xs = {0.0,  -0.0, dmin, -dmin, 0x1p-28, std::nextafter(0x1p-28, 0.0),
                            0.55, std::nextafter(0.55, 0.0), 22.0, std::nextafter(22.0, 0.0),
                            kInf, -kInf, kNaN, -kNaN, 1e300, -1e300, 1.0, -1.0, 0.5493, 354.9};
  RandomStream rs(7, RandomPurpose::kEnvironment, 11);
  for (int i = 0; i < 100000; ++i) xs.push_back((rs.Coin() ? 1 : -1) * RandomScaled(rs, -1074, 8));
  for (int i = 0; i <= 60001; ++i) xs.push_back(-30.0 + 60.0 * i / 60000);
  for (const auto form : {&dm::TanhArray, &dm::TanhArrayPortable}) {
    for (std::size_t n : {xs.size(), std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
      std::vector<double> ys(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(n));
      form(ys.data(), ys.size());
      std::size_t differing = 0, first = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (Bits(ys[i]) != Bits(dm::Tanh(xs[i]))) {
          if (differing++ == 0) first = i;
        }
      }
      INFO("n " << n << ", first differing input " << (first < n ? xs[first] : 0.0));
      CHECK(differing == 0);
    }
  }
}

// Inputs for the angle arrays: the special values, values on and next to every border the
// scalar functions branch on, and random ones of every magnitude; n mod 4 = 3 so that the last
// group of four is partial.
std::vector<double> AngleInputs(std::uint64_t seed) {
  const double dmin = std::numeric_limits<double>::denorm_min();
  std::vector<double> xs = {0.0, -0.0, dmin, -dmin, kInf, -kInf, kNaN, 1e300, -1e300, 1.6e6, -1.6e6,
                            0x1p-26, 0x1p-27, 0.4375, 0.6875, 1.1875, 2.4375};
  for (const double border : {dm::kPi / 4, dm::kPi, 3 * dm::kPi, dm::kPi / 2, 0.4375, 2.4375}) {
    for (const double v : {border, -border}) {
      xs.push_back(v);
      xs.push_back(std::nextafter(v, kInf));
      xs.push_back(std::nextafter(v, -kInf));
    }
  }
  RandomStream rs(seed, RandomPurpose::kEnvironment, 5);
  for (int i = 0; i < 60000; ++i) xs.push_back(rs.Uniform(-4 * dm::kPi, 4 * dm::kPi));
  for (int i = 0; i < 30000; ++i) xs.push_back((rs.Coin() ? 1 : -1) * RandomScaled(rs, -1074, 1024));
  // Next to multiples of pi/2, where SinCos reduces in more than one step.
  for (int k = -40; k <= 40; ++k) {
    const double m = k * (dm::kPi / 2);
    for (int j = 1; j <= 20; ++j) xs.push_back(m + j * 1e-12 * (rs.Coin() ? 1 : -1));
  }
  while (xs.size() % 4 != 3) xs.push_back(rs.Uniform(-1, 1));
  return xs;
}

TEST_CASE("WrapAngleArray, SinCosArray and Atan2Array give the scalar bits, in both forms",
          "[det_math]") {
  const std::vector<double> xs = AngleInputs(3);
  const std::vector<double> ys = AngleInputs(4);
  REQUIRE(xs.size() == ys.size());
  const std::size_t n = xs.size();
  for (const bool portable : {false, true}) {
    INFO((portable ? "portable" : "dispatched") << " form");
    std::size_t wrap_bad = 0, sin_bad = 0, cos_bad = 0, atan_bad = 0;
    std::vector<double> wrapped = xs, s(n), c(n), a(n);
    (portable ? dm::WrapAngleArrayPortable : dm::WrapAngleArray)(wrapped.data(), n);
    (portable ? dm::SinCosArrayPortable : dm::SinCosArray)(xs.data(), s.data(), c.data(), n);
    (portable ? dm::Atan2ArrayPortable : dm::Atan2Array)(ys.data(), xs.data(), a.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      double ws, wc;
      dm::SinCos(xs[i], &ws, &wc);
      wrap_bad += Bits(wrapped[i]) != Bits(dm::WrapAngle(xs[i]));
      sin_bad += Bits(s[i]) != Bits(ws);
      cos_bad += Bits(c[i]) != Bits(wc);
      atan_bad += Bits(a[i]) != Bits(dm::Atan2(ys[i], xs[i]));
    }
    CHECK(wrap_bad == 0);
    CHECK(sin_bad == 0);
    CHECK(cos_bad == 0);
    CHECK(atan_bad == 0);
    // Every pairing of signs, zeros and infinities for Atan2, and ratios on both sides of 2^60.
    const double specials[] = {0.0, -0.0, 1.0, -1.0, kInf, -kInf, kNaN, 0x1p70, -0x1p-70, 3e-310};
    std::vector<double> sy, sx;
    for (const double y : specials) {
      for (const double x : specials) {
        sy.push_back(y);
        sx.push_back(x);
      }
    }
    std::vector<double> sa(sy.size());
    (portable ? dm::Atan2ArrayPortable : dm::Atan2Array)(sy.data(), sx.data(), sa.data(), sy.size());
    for (std::size_t i = 0; i < sy.size(); ++i) {
      INFO("Atan2(" << sy[i] << ", " << sx[i] << ")");
      CHECK(Bits(sa[i]) == Bits(dm::Atan2(sy[i], sx[i])));
    }
  }
}

TEST_CASE("Sin and Cos are within 1 ulp on [-1000, 1000] and near multiples of pi/2",
          "[det_math]") {
  MaxError sin_err, cos_err;
  auto add = [&](double x) {
    const long double lx = x;
    sin_err.Add(x, dm::Sin(x), std::sin(lx));
    cos_err.Add(x, dm::Cos(x), std::cos(lx));
  };
  for (int i = 0; i <= 2000000; ++i) add(-1000.0 + 2000.0 * i / 2000000);
  for (int i = 0; i <= 200000; ++i) add(-4.0 + 8.0 * i / 200000);
  // The double nearest k pi/2 and its neighbours: the results are tiny there, which is where a
  // one-piece reduction would lose its relative accuracy.
  for (int k = -100000; k <= 100000; ++k) {
    const double x = static_cast<double>(k * (kPiL / 2));
    add(x);
    add(std::nextafter(x, kInf));
    add(std::nextafter(x, -kInf));
  }
  INFO("sin max " << sin_err.ulp << " ulp at " << sin_err.at);
  INFO("cos max " << cos_err.ulp << " ulp at " << cos_err.at);
  CHECK(sin_err.ulp < 1.0);
  CHECK(cos_err.ulp < 1.0);
}

TEST_CASE("Sin and Cos stay within 1 ulp for huge arguments (Payne-Hanek)", "[det_math]") {
  MaxError sin_err, cos_err;
  RandomStream rs(1, RandomPurpose::kEnvironment, 4);
  for (int i = 0; i < 300000; ++i) {
    const double x = (rs.Coin() ? 1 : -1) * RandomScaled(rs, 18, 1024);
    sin_err.Add(x, dm::Sin(x), std::sin(static_cast<long double>(x)));
    cos_err.Add(x, dm::Cos(x), std::cos(static_cast<long double>(x)));
  }
  INFO("sin max " << sin_err.ulp << " ulp at " << sin_err.at);
  INFO("cos max " << cos_err.ulp << " ulp at " << cos_err.at);
  CHECK(sin_err.ulp < 1.0);
  CHECK(cos_err.ulp < 1.0);
}

TEST_CASE("SinCos is bit-identical to Sin and Cos", "[det_math]") {
  RandomStream rs(1, RandomPurpose::kEnvironment, 5);
  for (int i = 0; i < 100000; ++i) {
    const double x = (rs.Coin() ? 1 : -1) * RandomScaled(rs, -30, 40);
    double s, c;
    dm::SinCos(x, &s, &c);
    REQUIRE(Bits(s) == Bits(dm::Sin(x)));
    REQUIRE(Bits(c) == Bits(dm::Cos(x)));
  }
}

TEST_CASE("Atan2 is within 2 ulp in all quadrants", "[det_math]") {
  MaxError err;
  auto add = [&](double y, double x) {
    err.Add(y, dm::Atan2(y, x), std::atan2(static_cast<long double>(y), static_cast<long double>(x)));
  };
  RandomStream rs(1, RandomPurpose::kEnvironment, 6);
  for (int i = 0; i < 1000000; ++i) {
    const double y = (rs.Coin() ? 1 : -1) * RandomScaled(rs, -30, 30);
    const double x = (rs.Coin() ? 1 : -1) * RandomScaled(rs, -30, 30);
    add(y, x);
  }
  for (int i = 0; i < 100000; ++i) {  // extreme ratios, including subnormal quotients
    add((rs.Coin() ? 1 : -1) * RandomScaled(rs, -1074, 1024),
        (rs.Coin() ? 1 : -1) * RandomScaled(rs, -1074, 1024));
  }
  for (int i = 0; i < 360000; ++i) {  // around the circle
    const long double a = -kPiL + 2 * kPiL * i / 360000;
    add(static_cast<double>(std::sin(a)), static_cast<double>(std::cos(a)));
  }
  INFO("max " << err.ulp << " ulp at y=" << err.at);
  CHECK(err.ulp < 2.0);
}

TEST_CASE("WrapAngle lands in [-pi, pi) and equals a mod 2 pi", "[det_math]") {
  CHECK(Bits(dm::WrapAngle(0.5)) == Bits(0.5));
  CHECK(Bits(dm::WrapAngle(-0.0)) == Bits(-0.0));
  CHECK(dm::WrapAngle(-dm::kPi) == -dm::kPi);
  CHECK(dm::WrapAngle(dm::kPi) == -dm::kPi);
  CHECK(std::isnan(dm::WrapAngle(kInf)));
  CHECK(std::isnan(dm::WrapAngle(kNaN)));
  RandomStream rs(1, RandomPurpose::kEnvironment, 7);
  double worst = 0;
  for (int i = 0; i < 500000; ++i) {
    const double a = i < 250000 ? rs.Uniform(-1000.0, 1000.0) : rs.Uniform(-12.0, 12.0);
    const double r = dm::WrapAngle(a);
    REQUIRE(r >= -dm::kPi);
    REQUIRE(r < dm::kPi);
    const long double two_pi = 2 * kPiL;
    long double d = static_cast<long double>(r) - static_cast<long double>(a);
    d -= two_pi * std::round(d / two_pi);  // angular difference, immune to the +-pi seam
    worst = std::max(worst, static_cast<double>(std::fabs(d)));
  }
  INFO("worst angular error " << worst);
  CHECK(worst < 5e-16);  // about one ulp of pi
  for (double a : {1e7, -3e9, 1e15, 1e300, -1e300}) {
    const double r = dm::WrapAngle(a);
    CHECK(r >= -dm::kPi);
    CHECK(r < dm::kPi);
    CHECK(std::fabs(dm::Sin(r) - dm::Sin(a)) < 1e-15);
    CHECK(std::fabs(dm::Cos(r) - dm::Cos(a)) < 1e-15);
  }
}

TEST_CASE("special values follow the C library conventions", "[det_math]") {
  const double dmin = std::numeric_limits<double>::denorm_min();
  CHECK(dm::Exp(0.0) == 1.0);
  CHECK(dm::Exp(-0.0) == 1.0);
  CHECK(dm::Exp(kInf) == kInf);
  CHECK(Bits(dm::Exp(-kInf)) == Bits(0.0));
  CHECK(std::isnan(dm::Exp(kNaN)));
  CHECK(dm::Exp(709.8) == kInf);
  CHECK(dm::Exp(1e300) == kInf);
  CHECK(dm::Exp(-746.0) == 0.0);
  CHECK(dm::Exp(-745.1) == dmin);
  CHECK(dm::Exp(709.78) < kInf);
  CHECK(dm::Exp(1e-300) == 1.0);

  CHECK(dm::Log(0.0) == -kInf);
  CHECK(dm::Log(-0.0) == -kInf);
  CHECK(std::isnan(dm::Log(-1.0)));
  CHECK(std::isnan(dm::Log(-kInf)));
  CHECK(std::isnan(dm::Log(kNaN)));
  CHECK(dm::Log(kInf) == kInf);
  CHECK(Bits(dm::Log(1.0)) == Bits(0.0));
  CHECK(UlpError(dm::Log(dmin), std::log(static_cast<long double>(dmin))) < 1.0);
  CHECK(UlpError(dm::Log(std::numeric_limits<double>::max()),
                 std::log(static_cast<long double>(std::numeric_limits<double>::max()))) < 1.0);

  CHECK(Bits(dm::Tanh(0.0)) == Bits(0.0));
  CHECK(Bits(dm::Tanh(-0.0)) == Bits(-0.0));
  CHECK(dm::Tanh(kInf) == 1.0);
  CHECK(dm::Tanh(-kInf) == -1.0);
  CHECK(dm::Tanh(25.0) == 1.0);
  CHECK(dm::Tanh(-1e300) == -1.0);
  CHECK(std::isnan(dm::Tanh(kNaN)));
  CHECK(dm::Tanh(dmin) == dmin);
  CHECK(dm::Tanh(1e-200) == 1e-200);

  CHECK(Bits(dm::Sin(0.0)) == Bits(0.0));
  CHECK(Bits(dm::Sin(-0.0)) == Bits(-0.0));
  CHECK(dm::Cos(0.0) == 1.0);
  CHECK(dm::Cos(-0.0) == 1.0);
  CHECK(dm::Sin(-dmin) == -dmin);
  CHECK(std::isnan(dm::Sin(kInf)));
  CHECK(std::isnan(dm::Sin(-kInf)));
  CHECK(std::isnan(dm::Cos(kInf)));
  CHECK(std::isnan(dm::Sin(kNaN)));
  CHECK(std::isnan(dm::Cos(kNaN)));
  CHECK(std::fabs(dm::Sin(std::numeric_limits<double>::max())) <= 1.0);

  // Every combination of zeros, infinities, NaN and finite values: same bits as std::atan2
  // (these results are exact constants, so glibc's own variant choice cannot matter).
  const double vals[] = {0.0, -0.0, 1.0, -1.0, 3.5, -2.25, dmin, -dmin, kInf, -kInf, 1e300, -1e-300};
  for (double y : vals) {
    for (double x : vals) {
      INFO("y=" << y << " x=" << x);
      const double want = std::atan2(y, x);
      const double got = dm::Atan2(y, x);
      if (std::isinf(x) || std::isinf(y) || x == 0 || y == 0) {
        CHECK(Bits(got) == Bits(want));
      } else {
        CHECK(UlpError(got, std::atan2(static_cast<long double>(y), static_cast<long double>(x))) < 2.0);
      }
    }
    CHECK(std::isnan(dm::Atan2(y, kNaN)));
    CHECK(std::isnan(dm::Atan2(kNaN, y)));
  }
}

// These bit patterns are part of the determinism contract (README.md, "Determinism contract"):
// every log, digest and golden file depends on them. If one changes, the algorithm or a constant
// changed, and that is an engine-version change, not a test to re-bless casually. Computed once
// from this implementation and checked to be identical with gcc -O0/-O2 and clang -O3
// -march=native.
TEST_CASE("pinned output bits of the deterministic math functions", "[det_math][pinned]") {
  struct Pin {
    const char* what;
    double (*f)();
    std::uint64_t bits;
  };
  const Pin pins[] = {
      {"dm::Exp(1.0)", [] { return dm::Exp(1.0); }, 0x4005bf0a8b14576aULL},
      {"dm::Exp(-0.5)", [] { return dm::Exp(-0.5); }, 0x3fe368b2fc6f960aULL},
      {"dm::Exp(700.25)", [] { return dm::Exp(700.25); }, 0x7f12fd8e4cbfa413ULL},
      {"dm::Exp(-740.0)", [] { return dm::Exp(-740.0); }, 0x0000000000000055ULL},
      {"dm::Log(10.0)", [] { return dm::Log(10.0); }, 0x40026bb1bbb55516ULL},
      {"dm::Log(0.75)", [] { return dm::Log(0.75); }, 0xbfd269621134db92ULL},
      {"dm::Log(1e-310)", [] { return dm::Log(1e-310); }, 0xc0864e69394d9508ULL},
      {"dm::Tanh(0.3)", [] { return dm::Tanh(0.3); }, 0x3fd2a4dda7d914faULL},
      {"dm::Tanh(0.9)", [] { return dm::Tanh(0.9); }, 0x3fe6ebe982d6605dULL},
      {"dm::Tanh(-5.5)", [] { return dm::Tanh(-5.5); }, 0xbfefffb9f2fc1e91ULL},
      {"dm::Sin(1.0)", [] { return dm::Sin(1.0); }, 0x3feaed548f090ceeULL},
      {"dm::Sin(3.0)", [] { return dm::Sin(3.0); }, 0x3fc210386db6d55bULL},
      {"dm::Sin(1000.5)", [] { return dm::Sin(1000.5); }, 0x3fefd948c50a7a0dULL},
      {"dm::Sin(1e7)", [] { return dm::Sin(1e7); }, 0x3fdaea414a8a3352ULL},
      {"dm::Sin(1e300)", [] { return dm::Sin(1e300); }, 0xbfea2c16b010e385ULL},
      {"dm::Cos(1.0)", [] { return dm::Cos(1.0); }, 0x3fe14a280fb5068cULL},
      {"dm::Cos(-2.5)", [] { return dm::Cos(-2.5); }, 0xbfe9a2f7ef858b7dULL},
      {"dm::Cos(123456.789)", [] { return dm::Cos(123456.789); }, 0x3faa74d27c41b22aULL},
      {"dm::Atan2(1.0, -2.0)", [] { return dm::Atan2(1.0, -2.0); }, 0x40056c6e7397f5aeULL},
      {"dm::Atan2(-0.3, 0.4)", [] { return dm::Atan2(-0.3, 0.4); }, 0xbfe4978fa3269ee0ULL},
      {"dm::Atan2(5.0, 0.2)", [] { return dm::Atan2(5.0, 0.2); }, 0x3ff87e3aa32878aeULL},
      {"dm::WrapAngle(100.0)", [] { return dm::WrapAngle(100.0); }, 0xbfe0fdaa22168c23ULL},
      {"dm::WrapAngle(-4.0)", [] { return dm::WrapAngle(-4.0); }, 0x400243f6a8885a31ULL},
      {"dm::WrapAngle(1e9)", [] { return dm::WrapAngle(1e9); }, 0x3fe27a05f7998d78ULL},
  };
  for (const Pin& pin : pins) {
    INFO(pin.what);
    CHECK(Bits(pin.f()) == pin.bits);
  }
}

}  // namespace
}  // namespace medea
