// Names for a controller's weights, "FROM->TO", in genome order (engine/controller.h gives the
// layout): e.g. "sun_bearing->rotation" for a perceptron, "proximity_3->hidden_0" and
// "hidden_0->translation" with hidden units, "bias->..." for the bias unit's weights.
#pragma once

#include <string>
#include <vector>

#include "engine/controller.h"
#include "scenario/scenario_spec.h"

namespace medea {

// The controller's input names in input order ("proximity_0".."proximity_7", "sun_bearing",
// "sun_distance", "food_bearing", "food_distance", "energy").
std::vector<std::string> InputNames(const std::vector<InputGroup>& groups);
// "translation", "rotation", then "harvest" for a third output.
std::vector<std::string> OutputNames(std::uint32_t outputs);

std::vector<std::string> WeightNames(const std::vector<InputGroup>& groups,
                                     const ControllerShape& shape);

}  // namespace medea
