// Flag checks that CLI11 does not have, shared by the commands_*.cpp files (which include CLI11).
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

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

// The integers of a comma-separated list ("0,6,12"); empty if an item is empty or does not fit T.
template <typename T>
std::vector<T> IntegerList(std::string_view text) {
  std::vector<T> values;
  while (true) {
    const std::string_view item = text.substr(0, text.find(','));
    T parsed{};
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), parsed);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size()) return {};
    values.push_back(parsed);
    if (item.size() == text.size()) return values;
    text.remove_prefix(item.size() + 1);
  }
}

// A flag that takes a comma-separated list of integers that fit T, bound to its text (read with
// IntegerList). CLI11's ->delimiter(',') drops empty items, so that "5,,7" would be 5,7 and ",5"
// 5: this refuses them, and "", as IntegerOf refuses an empty integer.
template <typename T>
CLI::Validator IntegerListOf() {
  const std::string expected =
      fmt::format("expected integers from {} to {}, comma-separated", std::numeric_limits<T>::min(),
                  std::numeric_limits<T>::max());
  return CLI::Validator(
      [expected](std::string& value) -> std::string {
        return IntegerList<T>(value).empty() ? expected + ", got " + value : "";
      },
      "");
}

}  // namespace medea
