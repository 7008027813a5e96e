// CRC32C (Castagnoli, polynomial 0x82F63B78 reflected), the checksum of the log format.
// Software slicing-by-8: the same bits on every machine, and far faster than the zstd and
// Cap'n Proto work it guards (docs/performance.md, "Event log").
#pragma once

#include <cstddef>
#include <cstdint>

namespace medea {

// Returns the CRC32C of `crc`'s data followed by data[0, n). Start a new checksum with 0.
std::uint32_t Crc32cExtend(std::uint32_t crc, const void* data, std::size_t n);

inline std::uint32_t Crc32c(const void* data, std::size_t n) { return Crc32cExtend(0, data, n); }

}  // namespace medea
