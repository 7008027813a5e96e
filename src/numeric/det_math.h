// The project's own transcendental functions (README.md, "Determinism contract").
//
// Why: glibc picks FMA or non-FMA code paths at run time, so std::sin and friends give different
// last bits on different CPUs. These functions are plain double arithmetic in a fixed order
// (compiled with -ffp-contract=off, no fast-math), so a given input gives the same bits on every
// x86-64 or ARM machine, with gcc or clang, at any optimisation level.
//
// Accuracy targets (checked in tests/numeric_math_test.cpp against long double references):
// a few ulp over the documented domain. Only std::sqrt, std::fabs, std::floor and friends that
// IEEE 754 requires to be correctly rounded or exact may be used in the implementation.
#pragma once

namespace medea::dm {

inline constexpr double kPi = 3.14159265358979323846;

double Exp(double x);              // e^x; overflow gives +inf, underflow 0
double Log(double x);              // natural log; x <= 0 gives -inf (0) or NaN (< 0)
double Tanh(double x);             // odd, |result| <= 1
double Sin(double x);              // best for |x| <= a few thousand radians
double Cos(double x);
void SinCos(double x, double* s, double* c);
double Atan2(double y, double x);  // in [-pi, pi], same quadrant conventions as std::atan2

// Wraps an angle into [-pi, pi).
double WrapAngle(double a);

}  // namespace medea::dm
