// Flag checks that CLI11 does not have, shared by the commands_*.cpp files (which include CLI11).
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <limits>
#include <string>
#include <type_traits>

#include <fmt/format.h>

namespace medea {

// An integer flag that must fit its type. CLI11 would read "-1" into an unsigned seed as
// 2^64 - 1, and clamp 2^64 to 2^64 - 1 (and 2^63 to 2^63 - 1 for a signed one) without a word:
// this refuses them, so that a typo never runs as another value.
template <typename T>
CLI::Validator IntegerOf() {
  static_assert(std::is_integral_v<T>);
  const std::string expected =
      fmt::format("expected an integer from {} to {}", std::numeric_limits<T>::min(),
                  std::numeric_limits<T>::max());
  return CLI::Validator(
      [expected](std::string& value) -> std::string {
        T parsed{};
        const char* end = value.data() + value.size();
        // from_chars takes no '+', and for an unsigned type no '-': both are refused.
        const auto [ptr, ec] = std::from_chars(value.data(), end, parsed);
        if (!value.empty() && ec == std::errc() && ptr == end) return "";
        return expected + ", got " + value;
      },
      std::is_signed_v<T> ? "INT" : "UINT");
}

}  // namespace medea
