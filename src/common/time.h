// Simulation time: an integer count of base units (docs/model.md, "Integer time").
// No floating-point time anywhere.
#pragma once

#include <cstdint>

namespace medea {

using Time = std::int64_t;

// One control step. Robots with their own period (asynchronous real-robot setup) step at
// multiples of their own period, which need not be a multiple of kStep.
inline constexpr Time kStep = 1000;

inline constexpr Time StepsToTime(std::int64_t steps) { return steps * kStep; }

}  // namespace medea
