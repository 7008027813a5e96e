// Flag checks that CLI11 does not have, shared by the commands_*.cpp files (which include CLI11).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace medea {

// CLI11 would read "-1" into an unsigned seed as 2^64 - 1 without a word.
inline CLI::Validator UnsignedInteger() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) return "";
        return "expected an integer >= 0, got " + value;
      },
      "UINT");
}

}  // namespace medea
