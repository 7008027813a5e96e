// Constants shared by det_math.cpp and tanh_array.cpp (internal to src/numeric): one definition
// of each, so that the scalar and the array forms of a function cannot drift apart. Changing any
// of them changes output bits (see det_math.cpp).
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

}  // namespace medea::dm
