#include "scenario/scenario_text.h"

#include <cmath>

#include <fmt/format.h>

namespace medea {
namespace {

constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

void AppendKey(std::string& out, std::string_view key, std::string_view value_text) {
  out += key;
  out += " = ";
  out += value_text;
  out += '\n';
}

void AppendFloat(std::string& out, std::string_view key, double value) {
  AppendKey(out, key, TomlFloatText(value));
}

void AppendInteger(std::string& out, std::string_view key, std::uint64_t value) {
  AppendKey(out, key, fmt::format("{}", value));
}

void AppendFlag(std::string& out, std::string_view key, bool value) {
  AppendKey(out, key, value ? "true" : "false");
}

void AppendName(std::string& out, std::string_view key, std::string_view name) {
  AppendKey(out, key, TomlStringText(name));
}

void AppendTableHeader(std::string& out, std::string_view header) {
  out += '\n';
  out += header;
  out += '\n';
}

std::string PointText(Vec2 p) {
  return fmt::format("[{}, {}]", TomlFloatText(p.x), TomlFloatText(p.y));
}

void AppendWorld(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[world]");
  AppendFloat(out, "width", spec.width);
  AppendFloat(out, "height", spec.height);
  for (const ObstacleSegment& obstacle : spec.obstacles) {
    AppendTableHeader(out, "[[world.obstacle]]");
    AppendKey(out, "a", PointText(obstacle.a));
    AppendKey(out, "b", PointText(obstacle.b));
    AppendFloat(out, "thickness", obstacle.thickness);
  }
}

void AppendRobots(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[robots]");
  AppendInteger(out, "count", spec.robot_count);
  AppendFloat(out, "radius", spec.robot_radius);
  AppendFloat(out, "sensor_range", spec.sensor_range);
  AppendFloat(out, "v_max", spec.v_max);
  AppendFloat(out, "w_max_deg", spec.w_max_deg);
}

void AppendController(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[controller]");
  AppendInteger(out, "hidden", spec.hidden);
  std::string inputs = "[";
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    if (i > 0) inputs += ", ";
    inputs += TomlStringText(InputGroupName(spec.inputs[i]));
  }
  inputs += "]";
  AppendKey(out, "inputs", inputs);
}

void AppendMedea(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[medea]");
  AppendInteger(out, "lifetime", spec.lifetime);
  AppendFloat(out, "radio_radius", spec.radio_radius);
  AppendFloat(out, "sigma_initial", spec.sigma_initial);
  AppendFloat(out, "sigma_min", spec.sigma_min);
  AppendFloat(out, "sigma_max", spec.sigma_max);
  AppendFloat(out, "alpha", spec.alpha);
  AppendName(out, "selection", SelectionMethodName(spec.selection));
  AppendInteger(out, "tournament_size", spec.tournament_size);
  AppendInteger(out, "max_list_size", spec.max_list_size);
  AppendFlag(out, "weight_bounds", spec.weight_bounds);
  AppendInteger(out, "restart_after_inactive_generations",
                spec.restart_after_inactive_generations);
}

// Written only for the (1+1) algorithms, in place of [medea], so that the text (and hash) of
// every mEDEA scenario stays what it was before there was a choice.
void AppendOnePlusOne(std::string& out, const ScenarioSpec& spec) {
  const OnePlusOneSpec& o = spec.one_plus_one;
  AppendTableHeader(out, "[algorithm]");
  AppendName(out, "kind", AlgorithmKindName(spec.algorithm));
  AppendTableHeader(out, "[one_plus_one]");
  AppendInteger(out, "evaluation_steps", o.evaluation_steps);
  AppendInteger(out, "recovery_steps", o.recovery_steps);
  AppendFloat(out, "p_reevaluate", o.p_reevaluate);
  AppendInteger(out, "max_reevaluations", o.max_reevaluations);
  AppendFloat(out, "sigma_initial", o.sigma_initial);
  AppendFloat(out, "sigma_min", o.sigma_min);
  AppendFloat(out, "sigma_max", o.sigma_max);
  AppendFloat(out, "weight_bound", o.weight_bound);
}

void AppendClock(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[clock]");
  AppendName(out, "mode", GenerationModeName(spec.generation_mode));
  AppendFloat(out, "period_drift", spec.period_drift);
  // Added after log format 1.0: written only when set (see AppendEnergy).
  if (spec.seconds_per_step != 0.0) AppendFloat(out, "seconds_per_step", spec.seconds_per_step);
}

void AppendSun(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[sun]");
  std::string positions = "[";
  for (std::size_t i = 0; i < spec.sun_positions.size(); ++i) {
    if (i > 0) positions += ", ";
    positions += PointText(spec.sun_positions[i]);
  }
  positions += "]";
  AppendKey(out, "positions", positions);
  AppendInteger(out, "switch_every_generations", spec.sun_switch_every_generations);
}

void AppendFood(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[food]");
  AppendInteger(out, "count", spec.food_count);
  AppendFloat(out, "radius", spec.food_radius);
  AppendFloat(out, "value", spec.food_value);
  AppendName(out, "regrow", RegrowRuleName(spec.regrow));
  AppendInteger(out, "regrow_delay", spec.regrow_delay);
  AppendInteger(out, "regrow_threshold", spec.regrow_threshold);
  AppendFloat(out, "regrow_slope", spec.regrow_slope);
  AppendFloat(out, "regrow_offset", spec.regrow_offset);
  AppendInteger(out, "lag_max", spec.lag_max);
}

void AppendEnergy(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[energy]");
  AppendFlag(out, "enabled", spec.energy_enabled);
  AppendInteger(out, "from_generation", spec.energy_from_generation);
  AppendFloat(out, "max", spec.energy_max);
  AppendFloat(out, "initial", spec.energy_initial);
  AppendFloat(out, "per_step", spec.energy_per_step);
  AppendFloat(out, "revival", spec.energy_revival);
  AppendName(out, "harvest", HarvestModeName(spec.harvest));
  AppendFloat(out, "fixed_cost", spec.fixed_cost);
  AppendName(out, "death", DeathRuleName(spec.death));
  // Keys added after log format 1.0 are written only when set, so that the text (and the hash
  // in every log header) of a scenario that does not use them stays what it was.
  const ScenarioSpec defaults;
  if (spec.refill != defaults.refill) AppendName(out, "refill", RefillRuleName(spec.refill));
  if (spec.energy_maturity_steps != defaults.energy_maturity_steps) {
    AppendInteger(out, "maturity_steps", spec.energy_maturity_steps);
  }
}

void AppendPressure(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[pressure]");
  AppendInteger(out, "start_step", spec.pressure_start_step);
  AppendInteger(out, "every", spec.pressure_every);
  AppendInteger(out, "increment", spec.pressure_increment);
}

// Added after log format 1.0: the table is written only when an effect is set, so that every
// other scenario's text stays what it was.
void AppendRealityGap(std::string& out, const ScenarioSpec& spec) {
  const RealityGapSpec& g = spec.gap;
  if (!g.Enabled()) return;
  AppendTableHeader(out, "[reality_gap]");
  AppendFloat(out, "binary_proximity_below", g.binary_proximity_below);
  AppendFloat(out, "dropout_per_minute", g.dropout_per_minute);
  AppendFloat(out, "dropout_contact_factor", g.dropout_contact_factor);
  AppendInteger(out, "dropout_steps", g.dropout_steps);
  AppendInteger(out, "sun_update_every", g.sun_update_every);
  AppendInteger(out, "sun_delay", g.sun_delay);
}

void AppendRun(std::string& out, const ScenarioSpec& spec) {
  AppendTableHeader(out, "[run]");
  AppendInteger(out, "generations", spec.generations);
  AppendInteger(out, "checkpoint_every", spec.checkpoint_every);
  AppendInteger(out, "snapshot_every", spec.snapshot_every);
  AppendFlag(out, "stop_at_extinction", spec.stop_at_extinction);
}

}  // namespace

std::string CanonicalScenarioText(const ScenarioSpec& spec) {
  std::string out;
  AppendKey(out, "name", TomlStringText(spec.name));
  AppendWorld(out, spec);
  AppendRobots(out, spec);
  AppendController(out, spec);
  if (spec.algorithm == AlgorithmKind::kMedea) {
    AppendMedea(out, spec);
  } else {
    AppendOnePlusOne(out, spec);
  }
  AppendClock(out, spec);
  AppendSun(out, spec);
  AppendFood(out, spec);
  AppendEnergy(out, spec);
  AppendPressure(out, spec);
  AppendRun(out, spec);
  AppendRealityGap(out, spec);
  return out;
}

std::uint64_t ScenarioTextHash(std::string_view canonical_text) {
  std::uint64_t hash = kFnvOffsetBasis;
  for (char c : canonical_text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  return hash;
}

std::string_view GenerationModeName(GenerationMode mode) {
  switch (mode) {
    case GenerationMode::kSynchronous: return "synchronous";
    case GenerationMode::kAsynchronous: return "asynchronous";
  }
  return "?";
}

std::string_view SelectionMethodName(SelectionMethod method) {
  switch (method) {
    case SelectionMethod::kRandom: return "random";
    case SelectionMethod::kKinTournament: return "kin_tournament";
  }
  return "?";
}

std::string_view AlgorithmKindName(AlgorithmKind kind) {
  switch (kind) {
    case AlgorithmKind::kMedea: return "medea";
    case AlgorithmKind::kOnePlusOneOnline: return "one_plus_one_online";
    case AlgorithmKind::kOnePlusOneRestartOnline: return "one_plus_one_restart_online";
  }
  return "?";
}

std::string_view InputGroupName(InputGroup group) {
  switch (group) {
    case InputGroup::kProximity: return "proximity";
    case InputGroup::kSun: return "sun";
    case InputGroup::kFood: return "food";
    case InputGroup::kEnergy: return "energy";
  }
  return "?";
}

std::string_view RegrowRuleName(RegrowRule rule) {
  switch (rule) {
    case RegrowRule::kFixedDelay: return "fixed";
    case RegrowRule::kActiveRobots: return "active_robots";
    case RegrowRule::kHarvestFraction: return "harvest_fraction";
  }
  return "?";
}

std::string_view HarvestModeName(HarvestMode mode) {
  switch (mode) {
    case HarvestMode::kWhole: return "whole";
    case HarvestMode::kFraction: return "fraction";
    case HarvestMode::kFixedCost: return "fixed_cost";
  }
  return "?";
}

std::string_view DeathRuleName(DeathRule rule) {
  switch (rule) {
    case DeathRule::kWaitForGenome: return "wait_for_genome";
    case DeathRule::kDeafThenListen: return "deaf_then_listen";
  }
  return "?";
}

std::string_view RefillRuleName(RefillRule rule) {
  switch (rule) {
    case RefillRule::kOnRevival: return "on_revival";
    case RefillRule::kAtDeath: return "at_death";
  }
  return "?";
}

std::string TomlFloatText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // fmt's "{}" is the shortest round-trip form (Dragonbox), independent of the C locale.
  std::string text = fmt::format("{}", value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string TomlStringText(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        // TOML forbids the other control characters raw in a basic string.
        if (byte < 0x20 || byte == 0x7f) {
          out += fmt::format("\\u{:04X}", byte);
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

}  // namespace medea
