// EncodeState and DecodeState: a run's ModelState (engine/model_state.h) as bytes, the content
// of a snapshot. Every value is written at its full width, little-endian (common/byte_stream.h),
// so equal states give equal bytes on every host; decoding the bytes of a state and encoding the
// result gives the same bytes again.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/result.h"
#include "engine/model_state.h"

namespace medea {

std::vector<std::uint8_t> EncodeState(const ModelState& state);

// Reads a state encoded by EncodeState into `state`, which must be allocated for the same world
// (robots, weights, food and the coverage grid sized as the run's): a snapshot whose sizes
// differ, or that is cut short or damaged in a way the sizes reveal, gives an error.
Result<Ok> DecodeState(std::span<const std::uint8_t> bytes, ModelState* state);

}  // namespace medea
