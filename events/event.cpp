#include "events/event.h"

#include <array>

namespace medea {
namespace {
constexpr std::array<std::string_view, kEventKindCount> kNames = {
    "birth",  "reception", "selection", "inactive",    "restart", "death",
    "revival", "harvest",  "environment", "checkpoint", "pose",      "lifetime",
    "evaluation", "champion"};
}  // namespace

std::string_view EventKindName(int kind_index) {
  if (kind_index < 0 || kind_index >= kEventKindCount) return "unknown";
  return kNames[static_cast<std::size_t>(kind_index)];
}

std::string_view EventKindName(const Event& event) {
  return EventKindName(static_cast<int>(event.index()));
}

Time EventTime(const Event& event) {
  return std::visit([](const auto& e) { return e.time; }, event);
}

}  // namespace medea
