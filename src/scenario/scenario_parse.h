// Parses scenario TOML text into a ScenarioSpec (docs/scenario_format.md).
//
// Errors name the source, the line (when the TOML parser gives one), the dotted key and what was
// expected, e.g.
//   scenarios/two_suns.toml:12: medea.radio_radius: expected a number > 0, got -3
// Unknown keys, wrong types and out-of-range values are all errors: a typo must never silently
// fall back to a default.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "common/result.h"
#include "scenario/scenario_spec.h"

namespace medea {

// Loads a file named inside a scenario (world.map), resolved by the caller relative to the
// scenario file. Returns its text or an Error. The engine does no file I/O; the CLI provides this.
using ScenarioFileLoader = std::function<Result<std::string>(const std::string& path)>;

struct ScenarioSource {
  std::string_view text;
  std::string_view name;                      // shown in errors, e.g. the file path
  std::span<const std::string> overrides;     // "dotted.key=value", applied after parsing
  ScenarioFileLoader load_file;               // may be empty if the scenario loads no files
};

// Overrides use TOML value syntax (`medea.radio_radius=64`, `medea.selection="kin_tournament"`);
// a value that is not valid TOML is taken as a bare string (`medea.selection=kin_tournament`).
// An override of an unknown key is an error like any other.
Result<ScenarioSpec> ParseScenario(const ScenarioSource& source);

}  // namespace medea
