// Stable identities that appear in logs. Slots in tables are addressed by these small integers,
// never by pointers.
#pragma once

#include <cstdint>

namespace medea {

using RobotId = std::uint32_t;
using FoodId = std::uint32_t;

// Unique, never reused, assigned in event order (docs/model.md, "Identity and genealogy").
using GenomeId = std::uint64_t;
inline constexpr GenomeId kNoGenome = ~GenomeId{0};

}  // namespace medea
