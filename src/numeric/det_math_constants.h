// Constants shared by det_math.cpp and the array forms (tanh_array.cpp, angle_arrays.cpp;
// internal to src/numeric): one definition of each, so that the scalar and the array forms of
// a function cannot drift apart. Changing any of them changes output bits (see det_math.cpp).
#pragma once

#include <cstdint>

namespace medea::dm {

// Adding, then subtracting, 1.5*2^52 rounds |x| < 2^51 to the nearest integer (ties to even) in
// the default rounding mode. For an integer k in that range, the bits of k + kRoundShift are
// kRoundShiftBits + k (as a 64-bit integer).
inline constexpr double kRoundShift = 0x1.8p52;
inline constexpr std::uint64_t kRoundShiftBits = 0x4338000000000000;

// ln 2 split so that k * kLn2Hi is exact for |k| < 2^21.
inline constexpr double kLn2Hi = 0x1.62e42fee00000p-1;
inline constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
inline constexpr double kInvLn2 = 0x1.71547652b82fep+0;

// (e^r - 1 - r) / r^2 on |r| <= ln2/2, fit error 1.4e-18.
inline constexpr double kExpQ[] = {
    0x1.0000000000000p-1,  0x1.5555555555557p-3,  0x1.5555555555556p-5,  0x1.11111111100dfp-7,
    0x1.6c16c16c162d6p-10, 0x1.a01a01abe62ddp-13, 0x1.a01a01a6d7808p-16, 0x1.71de02375656cp-19,
    0x1.27e4db67b4303p-22, 0x1.af4ddd84882fep-26, 0x1.1f72fc730b4ffp-29,
};

// Tanh's ranges: below kTanhTiny it returns x; below kTanhSeries, the odd polynomial below; from
// kTanhSaturated on, +-1 (tanh rounds to 1 there); between, 1 - 2 / (e^{2|x|} + 1).
inline constexpr double kTanhTiny = 0x1p-28;
inline constexpr double kTanhSeries = 0.55;
inline constexpr double kTanhSaturated = 22.0;

// (tanh(x) - x) / x^3 in z = x^2 on |x| <= 0.55, fit error 7.7e-18.
inline constexpr double kTanhP[] = {
    -0x1.5555555555555p-2, 0x1.1111111111032p-3,  -0x1.ba1ba1b9fec84p-5, 0x1.664f487713373p-6,
    -0x1.226e32f00cf0cp-7, 0x1.d6d339333f329p-9,  -0x1.7d97cfd138c28p-10, 0x1.34c5a8a996cd4p-11,
    -0x1.ec1091436eb2ap-13, 0x1.64fd88e9900a4p-14, -0x1.59a834187ce22p-16,
};

// (sin(x) - x) / x^3 as a polynomial in z = x^2 on z <= (pi/4)^2, fit error 2.0e-17.
inline constexpr double kSinS[] = {
    -0x1.5555555555555p-3, 0x1.1111111110bb2p-7,  -0x1.a01a019e83aaep-13,
    0x1.71de37968a100p-19, -0x1.ae600b02b6262p-26, 0x1.5e0b19f8b1451p-33,
};

// (cos(x) - 1 + x^2/2) / x^4 in z = x^2 on z <= (pi/4)^2, fit error 1.3e-18.
inline constexpr double kCosC[] = {
    0x1.5555555555555p-5,  -0x1.6c16c16c16967p-10, 0x1.a01a019f4eb01p-16,
    -0x1.27e4fa17da09ep-22, 0x1.1eeb68e93b64cp-29,  -0x1.907da367a37cbp-37,
};

// (t - atan(t)) / t^3 in z = t^2 on |t| <= 7/16, fit error 9.6e-17.
inline constexpr double kAtanP[] = {
    0x1.5555555555554p-2,  -0x1.9999999998863p-3, 0x1.24924923b09bfp-3,  -0x1.c71c71366bfc2p-4,
    0x1.745cff64fb1e8p-4,  -0x1.3b1161c0261b4p-4, 0x1.10ed20cc03917p-4,  -0x1.df0bad09fa62cp-5,
    0x1.9c616e7e61a95p-5,  -0x1.35dd3ba3a06adp-5, 0x1.1f7e7048b0a6fp-6,
};

// atan(c) for c = 1/2, 1, 3/2 and inf, in two parts (AtanNonNegative).
inline constexpr double kAtanHi[] = {0x1.dac670561bb4fp-2, 0x1.921fb54442d18p-1,
                                     0x1.f730bd281f69bp-1, 0x1.921fb54442d18p+0};
inline constexpr double kAtanLo[] = {0x1.a2b7f222f65e2p-56, 0x1.1a62633145c07p-55,
                                     0x1.007887af0cbbdp-56, 0x1.1a62633145c07p-54};

// pi/2 in 33-bit pieces (so fn * piece is exact for fn < 2^20) and their tails, for Cody-Waite.
inline constexpr double kInvPio2 = 0x1.45f306dc9c883p-1;
inline constexpr double kPio2_1 = 0x1.921fb54400000p+0;
inline constexpr double kPio2_1t = 0x1.0b4611a626331p-34;
inline constexpr double kPio2_2 = 0x1.0b4611a600000p-34;
inline constexpr double kPio2_2t = 0x1.3198a2e037073p-69;
inline constexpr double kPio2_3 = 0x1.3198a2e000000p-69;
inline constexpr double kPio2_3t = 0x1.b839a252049c1p-104;
inline constexpr double kPio2Hi = 0x1.921fb54442d18p+0;
inline constexpr double kPio2Lo = 0x1.1a62633145c07p-54;
inline constexpr double kPio4 = 0x1.921fb54442d18p-1;
inline constexpr double kPiLo = 0x1.1a62633145c07p-53;
inline constexpr double kTwoPiHi = 0x1.921fb54442d18p+2;
inline constexpr double kTwoPiLo = 0x1.1a62633145c07p-52;
inline constexpr double k3Pio4 = 0x1.2d97c7f3321d2p+1;

// Above this, fn = round(x * 2/pi) may exceed 2^20 and Cody-Waite is no longer exact.
inline constexpr double kMediumLimit = 1.6e6;

}  // namespace medea::dm
