// The harvesting and regrowth rules (docs/model.md, "Food and energy"), as pure functions of the
// scenario and the robot's state, so that tests can check each formula on its own.
#pragma once

#include "common/time.h"
#include "scenario/scenario_spec.h"

namespace medea {

struct HarvestOutcome {
  double amount = 0.0;         // taken from the item
  double gained = 0.0;         // kept by the robot: min(amount, room left)
  double altruism_cost = 0.0;  // max(0, min(item value, room left) - amount)
};

// harvest_output: h in [0, 1] (used by HarvestMode::kFraction only).
HarvestOutcome ComputeHarvest(const ScenarioSpec& spec, double energy, double harvest_output);

// Time until a harvested item is back. REQUIRES: amount > 0. At least one time unit.
Time RegrowDelay(const ScenarioSpec& spec, double amount, std::uint32_t active_robots,
                 std::uint32_t lag_max);

}  // namespace medea
