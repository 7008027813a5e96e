#include "scenario/scenario_keys.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace medea {
namespace {

constexpr double kMaxCount = std::numeric_limits<std::uint32_t>::max();
// Lengths in px: the arena's side bounds everything that lies in it.
constexpr double kMaxLength = 1e6;
// The radio may reach across the largest arena's diagonal (a "global" radio).
constexpr double kMaxRadio = 2e6;
// Energies, sigmas and regrow terms have no natural limit; beyond this they mean nothing.
constexpr double kMaxMagnitude = 1e9;
// A step number: 1e15 steps is 1e18 time units, well inside int64.
constexpr double kMaxStep = 1e15;

constexpr NumericKey Number(std::string_view path, std::string_view unit, double min,
                            bool min_inclusive, double max, bool max_inclusive = true) {
  return NumericKey{path, KeyType::kNumber, min, min_inclusive, max, max_inclusive, unit};
}
constexpr NumericKey Length(std::string_view path, std::string_view unit) {
  return Number(path, unit, 0, false, kMaxLength);
}
constexpr NumericKey Length0(std::string_view path, std::string_view unit) {
  return Number(path, unit, 0, true, kMaxLength);
}
constexpr NumericKey Magnitude(std::string_view path, std::string_view unit, bool zero_allowed) {
  return Number(path, unit, 0, zero_allowed, kMaxMagnitude);
}
constexpr NumericKey Integer(std::string_view path, std::string_view unit, double min,
                             double max = kMaxCount) {
  return NumericKey{path, KeyType::kInteger, min, true, max, true, unit};
}

constexpr NumericKey kKeys[] = {
    Length("world.width", "px"),
    Length("world.height", "px"),
    Length("world.obstacle.thickness", "px"),
    Integer("robots.count", "robots", 1, 100000),
    Length("robots.radius", "px"),
    Length("robots.sensor_range", "px"),
    Length("robots.v_max", "px/step"),
    Number("robots.w_max_deg", "deg/step", 0, false, 180),
    Integer("controller.hidden", "neurons", 0, 10000),
    Integer("medea.lifetime", "steps", 1),
    Number("medea.radio_radius", "px", 0, true, kMaxRadio),
    Magnitude("medea.sigma_initial", "", false),
    Magnitude("medea.sigma_min", "", false),
    Magnitude("medea.sigma_max", "", false),
    Number("medea.alpha", "", 0, true, 1, false),
    Integer("medea.tournament_size", "genomes", 1),
    Integer("medea.max_list_size", "genomes", 0),
    Integer("medea.restart_after_inactive_generations", "generations", 0),
    Integer("one_plus_one.evaluation_steps", "steps", 1),
    Integer("one_plus_one.recovery_steps", "steps", 0),
    Number("one_plus_one.p_reevaluate", "", 0, true, 1, false),
    Integer("one_plus_one.max_reevaluations", "", 0),
    Magnitude("one_plus_one.sigma_initial", "", false),
    Magnitude("one_plus_one.sigma_min", "", false),
    Magnitude("one_plus_one.sigma_max", "", false),
    Magnitude("one_plus_one.weight_bound", "", false),
    Number("clock.period_drift", "", 0, true, 0.5, false),
    Number("clock.seconds_per_step", "s", 0, true, 3600),
    Integer("sun.switch_every_generations", "generations", 0),
    Integer("food.count", "items", 0, 1000000),
    Length("food.radius", "px"),
    Magnitude("food.value", "energy", false),
    Integer("food.regrow_delay", "steps", 1),
    Integer("food.regrow_threshold", "robots", 0),
    Number("food.regrow_slope", "steps/robot", -kMaxMagnitude, true, kMaxMagnitude),
    Number("food.regrow_offset", "steps", -kMaxMagnitude, true, kMaxMagnitude),
    Integer("food.lag_max", "steps", 1),
    Integer("energy.from_generation", "generations", 0),
    Magnitude("energy.max", "energy", false),
    Magnitude("energy.initial", "energy", false),
    Magnitude("energy.per_step", "energy/step", true),
    Magnitude("energy.revival", "energy", false),
    Magnitude("energy.fixed_cost", "energy", true),
    Integer("energy.maturity_steps", "steps", 0),
    NumericKey{"pressure.start_step", KeyType::kStep, 0, true, kMaxStep, true, "steps"},
    Integer("pressure.every", "steps", 1),
    Integer("pressure.increment", "steps", 0),
    Length0("reality_gap.binary_proximity_below", "px"),
    Number("reality_gap.dropout_per_minute", "per minute", 0, true, kMaxMagnitude),
    Number("reality_gap.dropout_contact_factor", "", 1, true, kMaxMagnitude),
    Integer("reality_gap.dropout_steps", "steps", 1),
    Integer("reality_gap.sun_update_every", "steps", 0),
    Integer("reality_gap.sun_delay", "steps", 0),
    Integer("run.generations", "generations", 1),
    Integer("run.checkpoint_every", "steps", 0),
    Integer("run.snapshot_every", "generations", 0),
};

// The nearest values inside an exclusive bound: a millionth of the range's scale.
double Inside(double bound, double toward) {
  const double scale = std::max({std::fabs(bound), std::fabs(toward), 1.0});
  return bound + (toward > bound ? 1 : -1) * scale * 1e-6;
}

}  // namespace

bool NumericKey::Contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = min_inclusive ? x >= min : x > min;
  const bool below = max_inclusive ? x <= max : x < max;
  return above && below;
}

std::string NumericKey::Expected() const {
  if (type != KeyType::kNumber) return fmt::format("an integer in [{}, {}]", min, max);
  return fmt::format("a number in {}{}, {}{}", min_inclusive ? "[" : "(", min, max,
                     max_inclusive ? "]" : ")");
}

double NumericKey::Lowest() const {
  if (min_inclusive) return min;
  return type == KeyType::kNumber ? Inside(min, max) : min + 1;
}

double NumericKey::Highest() const {
  if (max_inclusive) return max;
  return type == KeyType::kNumber ? Inside(max, min) : max - 1;
}

std::span<const NumericKey> ScenarioNumericKeys() { return kKeys; }

const NumericKey* FindNumericKey(std::string_view path) {
  for (const NumericKey& key : kKeys) {
    if (key.path == path) return &key;
  }
  return nullptr;
}

const NumericKey& NumericKeyOf(std::string_view path) {
  if (const NumericKey* key = FindNumericKey(path)) return *key;
  throw std::logic_error(fmt::format("scenario key {} is not in the table of numeric keys", path));
}

}  // namespace medea
