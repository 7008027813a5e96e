// Reading scenario files from disk: the only place a scenario touches the file system. The
// engine and the parser work on text.
#pragma once

#include <string>
#include <vector>

#include "common/result.h"
#include "scenario/scenario_spec.h"

namespace medea {

Result<std::string> ReadTextFile(const std::string& path);

// Parses the scenario at `path`, resolving world.map relative to the scenario's folder, then
// applies the "key=value" overrides.
Result<ScenarioSpec> LoadScenarioFile(const std::string& path,
                                      const std::vector<std::string>& overrides);

}  // namespace medea
