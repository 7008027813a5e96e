// Tanh over an array: the controller's activations of every robot of a step at once.
//
// Each element gets exactly the bits of dm::Tanh (det_math.h): the same IEEE operations in the
// same order, lane by lane, four values at a time. Where Tanh branches on |x|, every lane takes
// every path and keeps its own by bit selects, so there is no mispredicted branch (the inputs'
// magnitudes are random from unit to unit) and the work runs in vector registers. On x86-64
// CPUs with AVX2 the four lanes are one 256-bit register, chosen at run time; elsewhere the same
// code runs on narrower registers. Neither FMA nor any reordering is involved (-ffp-contract=off,
// no fast-math), so the CPU changes the speed, never the result: tests/numeric_math_test.cpp
// checks both forms against dm::Tanh bit for bit.
#pragma once

#include <cstddef>

namespace medea::dm {

// values[i] = Tanh(values[i]) for i in [0, n).
void TanhArray(double* values, std::size_t n);

// The same without the run-time choice of registers (for tests).
void TanhArrayPortable(double* values, std::size_t n);

}  // namespace medea::dm
