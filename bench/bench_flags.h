// The benchmarks' flag values, read strictly: a value that is not wholly a number in range
// stops the program with exit status 2 and says which flag, rather than running with 0 (what
// strtoul and strtod make of "x") or throwing out of main (what stoul does).
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace medea::bench {

[[noreturn]] inline void BadFlag(const std::string& flag, const std::string& value,
                                 const char* wanted) {
  std::fprintf(stderr, "%s: %s takes %s, not '%s'\n", program_invocation_short_name,
               flag.c_str(), wanted, value.c_str());
  std::exit(2);
}

// A whole decimal number in [min, max].
inline std::uint64_t UnsignedFlag(const std::string& flag, const std::string& value,
                                  std::uint64_t min = 0,
                                  std::uint64_t max = std::numeric_limits<std::uint32_t>::max()) {
  const std::string wanted = "a whole number from " + std::to_string(min) + " to " +
                             std::to_string(max);
  if (value.empty() || value[0] < '0' || value[0] > '9') BadFlag(flag, value, wanted.c_str());
  errno = 0;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(value.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || n < min || n > max) BadFlag(flag, value, wanted.c_str());
  return n;
}

inline std::uint32_t U32Flag(const std::string& flag, const std::string& value,
                             std::uint32_t min = 0) {
  return static_cast<std::uint32_t>(UnsignedFlag(flag, value, min));
}

inline std::uint64_t U64Flag(const std::string& flag, const std::string& value,
                             std::uint64_t min = 0) {
  return UnsignedFlag(flag, value, min, std::numeric_limits<std::uint64_t>::max());
}

inline int IntFlag(const std::string& flag, const std::string& value, int min, int max) {
  return static_cast<int>(UnsignedFlag(flag, value, static_cast<std::uint64_t>(min),
                                       static_cast<std::uint64_t>(max)));
}

// A finite number of at least min.
inline double DoubleFlag(const std::string& flag, const std::string& value, double min) {
  char wanted[64];
  std::snprintf(wanted, sizeof wanted, "a number of at least %g", min);
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || errno != 0 || *end != '\0' || !std::isfinite(x) || x < min) {
    BadFlag(flag, value, wanted);
  }
  return x;
}

// A comma-separated list of whole numbers in [min, max].
inline std::vector<std::uint32_t> UnsignedListFlag(const std::string& flag,
                                                   const std::string& value, std::uint32_t min,
                                                   std::uint32_t max) {
  std::vector<std::uint32_t> list;
  std::stringstream in(value);
  std::string item;
  while (std::getline(in, item, ',')) {
    list.push_back(static_cast<std::uint32_t>(UnsignedFlag(flag, item, min, max)));
  }
  if (list.empty()) BadFlag(flag, value, "a comma-separated list of whole numbers");
  return list;
}

}  // namespace medea::bench
