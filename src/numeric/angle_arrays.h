// WrapAngle, SinCos and Atan2 over arrays: the headings and landmark bearings of every robot of
// a step at once.
//
// Each element gets exactly the bits of the dm:: function (det_math.h), as in tanh_array.h: the
// same IEEE operations in the same order, four lanes at a time, every lane taking each of the
// function's common paths and keeping its own by bit selects (the quadrant of a heading and the
// range of a bearing change from robot to robot, so the scalar branches mispredict). A group of
// four that has a lane on a rare path (non-finite values, huge angles, SinCos's extra reduction
// steps near a multiple of pi/2, Atan2's zeros and extreme ratios) is recomputed by the scalar
// function. AVX2 registers are chosen at run time where the CPU has them; the choice changes the
// speed, never the result (tests/numeric_math_test.cpp checks both forms bit for bit).
#pragma once

#include <cstddef>

namespace medea::dm {

// angles[i] = WrapAngle(angles[i]).
void WrapAngleArray(double* angles, std::size_t n);
// SinCos(x[i], &s[i], &c[i]).
void SinCosArray(const double* x, double* s, double* c, std::size_t n);
// out[i] = Atan2(y[i], x[i]).
void Atan2Array(const double* y, const double* x, double* out, std::size_t n);

// The same without the run-time choice of registers (for tests).
void WrapAngleArrayPortable(double* angles, std::size_t n);
void SinCosArrayPortable(const double* x, double* s, double* c, std::size_t n);
void Atan2ArrayPortable(const double* y, const double* x, double* out, std::size_t n);

}  // namespace medea::dm
