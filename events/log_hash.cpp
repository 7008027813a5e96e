#include "events/log_hash.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

namespace medea {

Result<std::uint64_t> LogFileHash(const std::string& path) {
  constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open " + path + ": " + std::strerror(errno)};
  std::vector<char> buffer(1 << 20);
  std::uint64_t hash = kOffsetBasis;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      hash ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)]);
      hash *= kPrime;
    }
  }
  if (in.bad()) return Error{"error reading " + path};
  return hash;
}

}  // namespace medea
