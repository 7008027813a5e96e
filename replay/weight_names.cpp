#include "replay/weight_names.h"

#include <fmt/format.h>

namespace medea {

std::vector<std::string> InputNames(const std::vector<InputGroup>& groups) {
  std::vector<std::string> names;
  for (InputGroup group : groups) {
    switch (group) {
      case InputGroup::kProximity:
        for (int i = 0; i < 8; ++i) names.push_back(fmt::format("proximity_{}", i));
        break;
      case InputGroup::kSun:
        names.insert(names.end(), {"sun_bearing", "sun_distance"});
        break;
      case InputGroup::kFood:
        names.insert(names.end(), {"food_bearing", "food_distance"});
        break;
      case InputGroup::kEnergy: names.push_back("energy"); break;
    }
  }
  return names;
}

std::vector<std::string> OutputNames(std::uint32_t outputs) {
  std::vector<std::string> names = {"translation", "rotation", "harvest"};
  names.resize(outputs);
  for (std::uint32_t o = 3; o < outputs; ++o) names[o] = fmt::format("output_{}", o);
  return names;
}

namespace {

// One layer's weights: for each unit of `to`, every unit of `from` then the bias.
void AppendLayer(const std::vector<std::string>& from, const std::vector<std::string>& to,
                 std::vector<std::string>* names) {
  for (const std::string& unit : to) {
    for (const std::string& source : from) names->push_back(source + "->" + unit);
    names->push_back("bias->" + unit);
  }
}

}  // namespace

std::vector<std::string> WeightNames(const std::vector<InputGroup>& groups,
                                     const ControllerShape& shape) {
  const std::vector<std::string> inputs = InputNames(groups);
  const std::vector<std::string> outputs = OutputNames(shape.outputs);
  std::vector<std::string> names;
  if (shape.hidden == 0) {
    AppendLayer(inputs, outputs, &names);
    return names;
  }
  std::vector<std::string> hidden;
  for (std::uint32_t h = 0; h < shape.hidden; ++h) hidden.push_back(fmt::format("hidden_{}", h));
  AppendLayer(inputs, hidden, &names);
  AppendLayer(hidden, outputs, &names);
  return names;
}

}  // namespace medea
