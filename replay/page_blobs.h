// The binary columns of the replay page (docs/viewer_format.md): quantised, delta-coded,
// gzip-compressed and base64-encoded, so that the browser inflates them with the standard
// DecompressionStream("gzip").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/result.h"

namespace medea {

// A column ready for the page: its element type name and count, and its bytes (little-endian).
struct PageBlob {
  std::string name;
  std::string type;  // "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"
  std::size_t length = 0;
  std::vector<std::uint8_t> bytes;
};

// Raw bytes of a plain array (the page, like every x86-64 and ARM host, is little-endian).
template <typename T>
PageBlob MakeBlob(std::string name, std::string type, std::span<const T> values) {
  static_assert(std::is_trivially_copyable_v<T>);
  PageBlob blob{std::move(name), std::move(type), values.size(), {}};
  const auto* first = reinterpret_cast<const std::uint8_t*>(values.data());
  blob.bytes.assign(first, first + values.size_bytes());
  return blob;
}

// Robot-major delta coding of a frame-major column of quantised values (element i * robots + r)
// modulo `modulus` (a power of two up to 2^16): per robot, element 0 is 0 and element i the
// difference from frame i - 1, wrapped into int8 when every difference fits, else int16. The
// start values (frame 0) are returned separately as uint16.
struct DeltaColumn {
  PageBlob deltas;
  PageBlob starts;
};
DeltaColumn DeltaCode(std::string name, const std::vector<std::uint16_t>& quantised,
                      std::size_t robots, std::uint32_t modulus);

// Robot-major ordinary differences of an int32 frame-major column (frame 0 from 0).
PageBlob DeltaCodeInt32(std::string name, const std::vector<std::int32_t>& values,
                        std::size_t robots);

// gzip (RFC 1952) of `data` at zlib level `level`.
Result<std::vector<std::uint8_t>> Gzip(std::span<const std::uint8_t> data, int level);

// Standard base64 (RFC 4648, with padding), no line breaks.
std::string Base64(std::span<const std::uint8_t> data);

}  // namespace medea
