// The statistics `medea plot` draws on its figures beyond the quartiles (replay/indicators.h's
// Quantile): confidence intervals on success rates.
#pragma once

#include <cstdint>

namespace medea {

// The two-sided 95% normal quantile, z such that P(|Z| <= z) = 0.95.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double low = 0;
  double high = 0;
};

// Wilson's score interval for `successes` out of `trials` (trials > 0): unlike the normal
// approximation it stays inside [0, 1] and has a width at 0 and at n successes, which is where
// the success rates of a population sweep mostly lie.
Interval WilsonInterval(std::uint64_t successes, std::uint64_t trials, double z = kZ95);

}  // namespace medea
