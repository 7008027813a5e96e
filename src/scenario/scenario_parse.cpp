#include "scenario/scenario_parse.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "scenario/scenario_keys.h"
#include "scenario/scenario_text.h"
#include "scenario/toml_describe.h"

// Parsing happens in three steps, each on a toml::table: parse the text, apply the --set
// overrides to the table, then convert the table to a ScenarioSpec. Because overrides edit the
// table, an overridden value goes through exactly the checks a value in the file does.
//
// Errors are thrown as ScenarioError inside this file and caught once, in ParseScenario (toml++
// reports syntax errors by throwing too). Each error names where the offending node came from:
// toml++ stamps every node it parses with the source path and line; nodes that an override made
// or moved in carry the path "--set" or no path at all, and are reported as coming from --set.

static_assert(TOML_EXCEPTIONS, "the scenario parser expects toml++ to report errors by throwing");

namespace medea {
namespace {

constexpr std::string_view kOverrideSource = "--set";
constexpr std::string_view kUnnamedSource = "<scenario>";
constexpr std::string_view kPointExpected = "an [x, y] pair of numbers";

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "name:line" for a node parsed from a file, "--set" for a node an override made.
std::string Where(const toml::source_region& source) {
  if (!source.path || *source.path == kOverrideSource) return std::string(kOverrideSource);
  if (source.begin.line == 0) return *source.path;
  return fmt::format("{}:{}", *source.path, source.begin.line);
}

// Whether a node came from a --set override rather than from a file.
bool FromOverride(const toml::node* node) {
  if (node == nullptr) return false;
  const toml::source_region& source = node->source();
  return !source.path || *source.path == kOverrideSource;
}

// Which of two keys a check between them blames: `usual`, unless only the other one came from
// --set, so that the error names the value the user set (docs/scenario_format.md, "Checks across
// tables").
bool BlameOther(const toml::node* usual, const toml::node* other) {
  return FromOverride(other) && !FromOverride(usual);
}

// A node as the user wrote it, for the "got" part of errors.
std::string Describe(const toml::node& node) { return DescribeTomlNode(node); }

std::string Join(std::initializer_list<std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

// Parses TOML text; a syntax error becomes "name:line:column: description".
toml::table ParseToml(std::string_view text, std::string_view name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    const toml::source_position& begin = error.source().begin;
    throw ScenarioError(
        fmt::format("{}:{}:{}: {}", name, begin.line, begin.column, error.description()));
  }
}

// ---- Overrides ------------------------------------------------------------------------------

[[noreturn]] void FailOverride(std::string_view key, std::string_view expected,
                               std::string_view got) {
  throw ScenarioError(fmt::format("{}: {}: expected {}, got {}", kOverrideSource, key, expected,
                                  TomlStringText(got)));
}

std::string_view Trim(std::string_view text) {
  constexpr std::string_view kSpace = " \t";
  const std::size_t first = text.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpace) - first + 1);
}

bool IsBareKey(std::string_view segment) {
  if (segment.empty()) return false;
  for (char c : segment) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::vector<std::string> SplitDottedKey(std::string_view key) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string_view segment = key.substr(start, dot - start);
    if (!IsBareKey(segment)) FailOverride(key, "a dotted key of bare names", key);
    segments.emplace_back(segment);
    if (dot == std::string_view::npos) return segments;
    start = dot + 1;
  }
}

// Sets table[key] to the value as TOML ("64", "\"x\"", "[[1.0, 2.0]]"), or else to the raw text
// as a string.
void SetOverrideValue(toml::table& table, const std::string& key, std::string_view value) {
  try {
    toml::table holder = toml::parse(fmt::format("v = {}", value), kOverrideSource);
    // More than one key means the value smuggled in a newline and another key: not one value.
    if (holder.size() == 1 && holder.contains("v")) {
      table.insert_or_assign(key, std::move(*holder.get("v")));  // moving keeps the source
      return;
    }
  } catch (const toml::parse_error&) {
    // Not TOML: fall through to a bare string.
  }
  table.insert_or_assign(key, std::string(value));
}

void ApplyOverride(toml::table& root, std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    throw ScenarioError(fmt::format("{}: expected dotted.key=value, got {}", kOverrideSource,
                                    TomlStringText(assignment)));
  }
  const std::string_view key = Trim(assignment.substr(0, equals));
  const std::vector<std::string> segments = SplitDottedKey(key);
  toml::table* table = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    walked += (i > 0 ? "." : "") + segments[i];
    toml::node* child = table->get(segments[i]);
    if (child == nullptr) {
      child = table->insert_or_assign(segments[i], toml::table{}).first->second.as_table();
    }
    if (!child->is_table()) {
      throw ScenarioError(fmt::format("{}: {}: expected a table to hold {}, got {}",
                                      kOverrideSource, walked, key, Describe(*child)));
    }
    table = child->as_table();
  }
  SetOverrideValue(*table, segments.back(), Trim(assignment.substr(equals + 1)));
}

// ---- Conversion -----------------------------------------------------------------------------

// One table of the document (null when the document lacks it), with its dotted path for errors.
// `fallback_name` names the document in errors about keys that are absent.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string path, std::string label,
              std::string_view fallback_name)
      : table_(table), path_(std::move(path)), label_(std::move(label)),
        fallback_name_(fallback_name) {}

  const toml::node* Get(std::string_view key) const {
    return table_ == nullptr ? nullptr : table_->get(key);
  }

  std::string KeyPath(std::string_view key) const {
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }

  // `node` may be null (an absent key): the error then names the document without a line.
  [[noreturn]] void Fail(const toml::node* node, std::string_view key, std::string_view expected,
                         std::string_view got) const {
    const std::string where = node != nullptr ? Where(node->source()) : std::string(fallback_name_);
    throw ScenarioError(fmt::format("{}: {}: expected {}, got {}", where, KeyPath(key), expected, got));
  }
  [[noreturn]] void Fail(const toml::node* node, std::string_view key,
                         std::string_view expected) const {
    Fail(node, key, expected, node != nullptr ? Describe(*node) : "nothing");
  }

  // Every key of the table must be one of `valid`, so that a typo is never a silent default.
  void CheckKeys(std::initializer_list<std::string_view> valid) const {
    if (table_ == nullptr) return;
    for (auto&& [key, node] : *table_) {
      bool known = false;
      for (std::string_view name : valid) known = known || key.str() == name;
      if (known) continue;
      const toml::source_region& source = key.source().path ? key.source() : node.source();
      throw ScenarioError(fmt::format("{}: {}: expected a key of {} (one of {}), got unknown key {}",
                                      Where(source), KeyPath(key.str()), label_, Join(valid),
                                      TomlStringText(key.str())));
    }
  }

  TableReader Table(std::string_view key) const {
    const toml::node* node = Get(key);
    if (node != nullptr && !node->is_table()) Fail(node, key, "a table");
    const toml::table* table = node != nullptr ? node->as_table() : nullptr;
    return TableReader(table, KeyPath(key), fmt::format("[{}]", KeyPath(key)), fallback_name_);
  }

  // A number in the range that the table of numeric keys gives `range` (scenario_keys.h).
  double Number(std::string_view key, double fallback, const NumericKey& range) const {
    const toml::node* node = Get(key);
    if (node == nullptr) return fallback;
    const std::optional<double> value = NumberOf(*node);
    if (!value || !range.Contains(*value)) Fail(node, key, range.Expected());
    return *value;
  }
  double Number(std::string_view key, double fallback) const {
    return Number(key, fallback, NumericKeyOf(KeyPath(key)));
  }

  std::uint32_t Count(std::string_view key, std::uint32_t fallback) const {
    return static_cast<std::uint32_t>(Integer(key, fallback, NumericKeyOf(KeyPath(key))));
  }

  // An integer >= 0 stored as uint64 (a step number); TOML integers stop at 2^63 - 1.
  std::uint64_t Step(std::string_view key, std::uint64_t fallback) const {
    return Integer(key, fallback, NumericKeyOf(KeyPath(key)));
  }

  // An integer in the key's range, its bounds stated one at a time ("an integer >= 1").
  std::uint64_t Integer(std::string_view key, std::uint64_t fallback, const NumericKey& range) const {
    const toml::node* node = Get(key);
    if (node == nullptr) return fallback;
    const auto min = static_cast<std::int64_t>(range.min);
    const auto max = static_cast<std::int64_t>(range.max);
    const std::string expected = fmt::format("an integer >= {}", min);
    if (!node->is_integer()) Fail(node, key, expected);
    const std::int64_t value = node->as_integer()->get();
    if (value < min) Fail(node, key, expected);
    if (value > max) Fail(node, key, fmt::format("an integer <= {}", max));
    return static_cast<std::uint64_t>(value);
  }

  bool Flag(std::string_view key, bool fallback) const {
    const toml::node* node = Get(key);
    if (node == nullptr) return fallback;
    if (!node->is_boolean()) Fail(node, key, "true or false");
    return node->as_boolean()->get();
  }

  std::string String(std::string_view key, std::string fallback) const {
    const toml::node* node = Get(key);
    if (node == nullptr) return fallback;
    if (!node->is_string()) Fail(node, key, "a string");
    return node->as_string()->get();
  }

  // A string naming one of `values`, spelt as `name_of` spells it.
  template <typename Enum, typename NameOf>
  Enum Choice(std::string_view key, Enum fallback, std::initializer_list<Enum> values,
              NameOf name_of) const {
    const toml::node* node = Get(key);
    if (node == nullptr) return fallback;
    if (node->is_string()) {
      for (Enum value : values) {
        if (node->as_string()->get() == name_of(value)) return value;
      }
    }
    Fail(node, key, ExpectedOneOf(values, name_of));
  }

  // An [x, y] pair of finite numbers.
  Vec2 Point(const toml::node* node, std::string_view key) const {
    const toml::array* array = node != nullptr ? node->as_array() : nullptr;
    if (array == nullptr || array->size() != 2) Fail(node, key, kPointExpected);
    const std::optional<double> x = NumberOf((*array)[0]);
    const std::optional<double> y = NumberOf((*array)[1]);
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) Fail(node, key, kPointExpected);
    return {*x, *y};
  }

  // A point that must be present; when absent, the error points at `owner` (the enclosing
  // table) and says it got nothing.
  Vec2 RequiredPoint(std::string_view key, const toml::node& owner) const {
    const toml::node* node = Get(key);
    if (node == nullptr) Fail(&owner, key, kPointExpected, "nothing");
    return Point(node, key);
  }

  template <typename Enum, typename NameOf>
  static std::string ExpectedOneOf(std::initializer_list<Enum> values, NameOf name_of) {
    std::string text = "one of ";
    bool first = true;
    for (Enum value : values) {
      text += first ? "" : ", ";
      text += TomlStringText(name_of(value));
      first = false;
    }
    return text;
  }

 private:
  // TOML integers are accepted where a number is expected (width = 1024).
  static std::optional<double> NumberOf(const toml::node& node) {
    if (node.is_integer()) return static_cast<double>(node.as_integer()->get());
    if (node.is_floating_point()) return node.as_floating_point()->get();
    return std::nullopt;
  }

  const toml::table* table_;
  std::string path_;
  std::string label_;
  std::string_view fallback_name_;
};

std::string IndexedKey(std::string_view key, std::size_t index) {
  return fmt::format("{}[{}]", key, index);
}

// Appends the obstacles of an array of tables (`[[world.obstacle]]` or a map's `[[obstacle]]`).
void ReadObstacles(const TableReader& parent, std::string_view key,
                   std::vector<ObstacleSegment>& obstacles) {
  const toml::node* node = parent.Get(key);
  if (node == nullptr) return;
  const toml::array* array = node->as_array();
  const std::string expected = fmt::format("an array of tables [[{}]]", parent.KeyPath(key));
  if (array == nullptr) parent.Fail(node, key, expected);
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = (*array)[i];
    if (!element.is_table()) parent.Fail(&element, IndexedKey(key, i), expected);
    const TableReader obstacle(element.as_table(), parent.KeyPath(IndexedKey(key, i)),
                               fmt::format("[[{}]]", parent.KeyPath(key)), "");
    obstacle.CheckKeys({"a", "b", "thickness"});
    // The endpoints have no sensible default; an obstacle without them is a mistake. An absent
    // endpoint is reported at the obstacle's own line.
    ObstacleSegment segment;
    segment.a = obstacle.RequiredPoint("a", element);
    segment.b = obstacle.RequiredPoint("b", element);
    segment.thickness = obstacle.Number("thickness", segment.thickness,
                                       NumericKeyOf("world.obstacle.thickness"));
    obstacles.push_back(segment);
  }
}

// The path of a map file as errors name it: relative to the scenario file, like the loader's.
std::string MapDisplayPath(std::string_view scenario_name, std::string_view map) {
  const std::filesystem::path base = std::filesystem::path(scenario_name).parent_path();
  return (base / std::filesystem::path(map)).lexically_normal().string();
}

void ReadMap(const TableReader& world, const ScenarioSource& source, std::string_view name,
             std::vector<ObstacleSegment>& obstacles) {
  const toml::node* node = world.Get("map");
  if (node == nullptr) return;
  const std::string map = world.String("map", "");
  if (map.empty()) world.Fail(node, "map", "a non-empty path");
  if (!source.load_file) {
    world.Fail(node, "map", "no map file (this scenario source cannot load files)");
  }
  Result<std::string> text = source.load_file(map);
  if (!text) {
    throw ScenarioError(fmt::format("{}: {}: {}", Where(node->source()), world.KeyPath("map"),
                                    text.error()));
  }
  const std::string map_name = MapDisplayPath(name, map);
  const toml::table root = ParseToml(*text, map_name);
  const TableReader map_reader(&root, "", "a map file", map_name);
  map_reader.CheckKeys({"description", "obstacle"});
  (void)map_reader.String("description", "");
  ReadObstacles(map_reader, "obstacle", obstacles);
}

void ReadWorld(const TableReader& world, const ScenarioSource& source, std::string_view name,
               ScenarioSpec& spec) {
  world.CheckKeys({"width", "height", "map", "obstacle"});
  spec.width = world.Number("width", spec.width);
  spec.height = world.Number("height", spec.height);
  ReadObstacles(world, "obstacle", spec.obstacles);
  ReadMap(world, source, name, spec.obstacles);
}

void ReadRobots(const TableReader& robots, ScenarioSpec& spec) {
  robots.CheckKeys({"count", "radius", "sensor_range", "v_max", "w_max_deg"});
  spec.robot_count = robots.Count("count", spec.robot_count);
  spec.robot_radius = robots.Number("radius", spec.robot_radius);
  spec.sensor_range = robots.Number("sensor_range", spec.sensor_range);
  spec.v_max = robots.Number("v_max", spec.v_max);
  spec.w_max_deg = robots.Number("w_max_deg", spec.w_max_deg);
}

void ReadInputs(const TableReader& controller, ScenarioSpec& spec) {
  const toml::node* node = controller.Get("inputs");
  if (node == nullptr) return;
  const std::initializer_list<InputGroup> kAll = {InputGroup::kProximity, InputGroup::kSun,
                                                   InputGroup::kFood, InputGroup::kEnergy};
  const std::string expected_name = TableReader::ExpectedOneOf(kAll, InputGroupName);
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty()) {
    controller.Fail(node, "inputs", fmt::format("a non-empty list of input names ({})", expected_name));
  }
  spec.inputs.clear();
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = (*array)[i];
    const std::string key = IndexedKey("inputs", i);
    std::optional<InputGroup> group;
    for (InputGroup candidate : kAll) {
      if (element.is_string() && element.as_string()->get() == InputGroupName(candidate)) {
        group = candidate;
      }
    }
    if (!group) controller.Fail(&element, key, expected_name);
    for (InputGroup earlier : spec.inputs) {
      if (earlier == *group) controller.Fail(&element, key, "an input not listed before");
    }
    spec.inputs.push_back(*group);
  }
}

void ReadController(const TableReader& controller, ScenarioSpec& spec) {
  controller.CheckKeys({"hidden", "inputs"});
  spec.hidden = controller.Count("hidden", spec.hidden);
  ReadInputs(controller, spec);
}

// lo <= hi, else an error on hi (or on lo when hi is absent from the file, so that the error
// points at a value the user wrote); on the one given with --set when the other is not.
void CheckOrder(const TableReader& table, std::string_view lo_key, double lo,
                std::string_view hi_key, double hi) {
  if (lo <= hi) return;
  const toml::node* lo_node = table.Get(lo_key);
  const toml::node* hi_node = table.Get(hi_key);
  if (hi_node != nullptr && !BlameOther(hi_node, lo_node)) {
    table.Fail(hi_node, hi_key,
               fmt::format("a number >= {} ({})", table.KeyPath(lo_key), TomlFloatText(lo)));
  }
  table.Fail(lo_node, lo_key,
             fmt::format("a number <= {} ({})", table.KeyPath(hi_key), TomlFloatText(hi)));
}

void ReadMedea(const TableReader& medea, ScenarioSpec& spec) {
  medea.CheckKeys({"lifetime", "radio_radius", "sigma_initial", "sigma_min", "sigma_max", "alpha",
                   "selection", "tournament_size", "max_list_size", "weight_bounds",
                   "restart_after_inactive_generations"});
  spec.lifetime = medea.Count("lifetime", spec.lifetime);
  spec.radio_radius = medea.Number("radio_radius", spec.radio_radius);
  spec.sigma_initial = medea.Number("sigma_initial", spec.sigma_initial);
  spec.sigma_min = medea.Number("sigma_min", spec.sigma_min);
  spec.sigma_max = medea.Number("sigma_max", spec.sigma_max);
  CheckOrder(medea, "sigma_min", spec.sigma_min, "sigma_max", spec.sigma_max);
  CheckOrder(medea, "sigma_min", spec.sigma_min, "sigma_initial", spec.sigma_initial);
  CheckOrder(medea, "sigma_initial", spec.sigma_initial, "sigma_max", spec.sigma_max);
  spec.alpha = medea.Number("alpha", spec.alpha);
  spec.selection = medea.Choice("selection", spec.selection,
                                {SelectionMethod::kRandom, SelectionMethod::kKinTournament},
                                SelectionMethodName);
  spec.tournament_size = medea.Count("tournament_size", spec.tournament_size);
  spec.max_list_size = medea.Count("max_list_size", spec.max_list_size);
  spec.weight_bounds = medea.Flag("weight_bounds", spec.weight_bounds);
  spec.restart_after_inactive_generations = medea.Count(
      "restart_after_inactive_generations", spec.restart_after_inactive_generations);
}

void ReadOnePlusOne(const TableReader& table, ScenarioSpec& spec) {
  table.CheckKeys({"evaluation_steps", "recovery_steps", "p_reevaluate", "max_reevaluations",
                   "sigma_initial", "sigma_min", "sigma_max", "weight_bound"});
  OnePlusOneSpec& o = spec.one_plus_one;
  o.evaluation_steps = table.Count("evaluation_steps", o.evaluation_steps);
  o.recovery_steps = table.Count("recovery_steps", o.recovery_steps);
  if (o.recovery_steps >= o.evaluation_steps) {
    if (BlameOther(table.Get("recovery_steps"), table.Get("evaluation_steps"))) {
      table.Fail(table.Get("evaluation_steps"), "evaluation_steps",
                 fmt::format("an integer > one_plus_one.recovery_steps ({})", o.recovery_steps));
    }
    table.Fail(table.Get("recovery_steps"), "recovery_steps",
               fmt::format("an integer < one_plus_one.evaluation_steps ({})", o.evaluation_steps));
  }
  o.p_reevaluate = table.Number("p_reevaluate", o.p_reevaluate);
  o.max_reevaluations = table.Count("max_reevaluations", o.max_reevaluations);
  o.sigma_initial = table.Number("sigma_initial", o.sigma_initial);
  o.sigma_min = table.Number("sigma_min", o.sigma_min);
  o.sigma_max = table.Number("sigma_max", o.sigma_max);
  CheckOrder(table, "sigma_min", o.sigma_min, "sigma_max", o.sigma_max);
  o.weight_bound = table.Number("weight_bound", o.weight_bound);
  // The evaluation is the robot's period: what a generation is to mEDEA. No radio.
  spec.lifetime = o.evaluation_steps;
  spec.radio_radius = 0.0;
}

// A table that belongs to another algorithm than the scenario's: an error at its first key.
void RefuseTable(const TableReader& top, std::string_view key, const ScenarioSpec& spec) {
  const toml::node* node = top.Get(key);
  if (node == nullptr) return;
  const std::string expected =
      fmt::format("no [{}] table, because algorithm.kind is {}", key,
                  TomlStringText(AlgorithmKindName(spec.algorithm)));
  const toml::table* table = node->as_table();
  if (table == nullptr || table->empty()) top.Fail(node, key, expected);
  for (auto&& [first_key, first_node] : *table) {
    const toml::source_region& source =
        first_key.source().path ? first_key.source() : first_node.source();
    throw ScenarioError(fmt::format("{}: {}.{}: expected {}, got {}", Where(source),
                                    top.KeyPath(key), first_key.str(), expected,
                                    Describe(first_node)));
  }
}

// [algorithm], then the table of the algorithm chosen; the other's is refused.
void ReadAlgorithm(const TableReader& top, ScenarioSpec& spec) {
  const TableReader algorithm = top.Table("algorithm");
  algorithm.CheckKeys({"kind"});
  spec.algorithm = algorithm.Choice(
      "kind", spec.algorithm,
      {AlgorithmKind::kMedea, AlgorithmKind::kOnePlusOneOnline,
       AlgorithmKind::kOnePlusOneRestartOnline},
      AlgorithmKindName);
  if (spec.algorithm == AlgorithmKind::kMedea) {
    RefuseTable(top, "one_plus_one", spec);
    ReadMedea(top.Table("medea"), spec);
  } else {
    RefuseTable(top, "medea", spec);
    ReadOnePlusOne(top.Table("one_plus_one"), spec);
  }
}

void ReadClock(const TableReader& clock, ScenarioSpec& spec) {
  clock.CheckKeys({"mode", "period_drift", "seconds_per_step"});
  spec.generation_mode = clock.Choice(
      "mode", spec.generation_mode, {GenerationMode::kSynchronous, GenerationMode::kAsynchronous},
      GenerationModeName);
  spec.period_drift = clock.Number("period_drift", spec.period_drift);
  // Drift is a property of per-robot clocks; on the common grid it would be silently ignored.
  if (spec.period_drift > 0.0 && spec.generation_mode == GenerationMode::kSynchronous) {
    clock.Fail(clock.Get("period_drift"), "period_drift",
               "0 when clock.mode is \"synchronous\"");
  }
  spec.seconds_per_step = clock.Number("seconds_per_step", spec.seconds_per_step);
}

void ReadSun(const TableReader& sun, ScenarioSpec& spec) {
  sun.CheckKeys({"positions", "switch_every_generations"});
  const toml::node* node = sun.Get("positions");
  if (node != nullptr) {
    const toml::array* array = node->as_array();
    if (array == nullptr) sun.Fail(node, "positions", "a list of [x, y] points");
    const std::string inside = fmt::format("an [x, y] point inside the {} x {} arena",
                                           TomlFloatText(spec.width), TomlFloatText(spec.height));
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string key = IndexedKey("positions", i);
      const Vec2 p = sun.Point(&(*array)[i], key);
      if (p.x < 0.0 || p.x > spec.width || p.y < 0.0 || p.y > spec.height) {
        sun.Fail(&(*array)[i], key, inside);
      }
      spec.sun_positions.push_back(p);
    }
  }
  spec.sun_switch_every_generations =
      sun.Count("switch_every_generations", spec.sun_switch_every_generations);
}

void CheckSunInput(const TableReader& sun, const ScenarioSpec& spec) {
  bool uses_sun = false;
  for (InputGroup group : spec.inputs) uses_sun = uses_sun || group == InputGroup::kSun;
  if (uses_sun && spec.sun_positions.empty()) {
    sun.Fail(sun.Get("positions"), "positions",
             "a non-empty list of [x, y] points, because controller.inputs contains \"sun\"");
  }
}

void ReadFood(const TableReader& food, ScenarioSpec& spec) {
  food.CheckKeys({"count", "radius", "value", "regrow", "regrow_delay", "regrow_threshold",
                  "regrow_slope", "regrow_offset", "lag_max"});
  spec.food_count = food.Count("count", spec.food_count);
  spec.food_radius = food.Number("radius", spec.food_radius);
  spec.food_value = food.Number("value", spec.food_value);
  spec.regrow = food.Choice(
      "regrow", spec.regrow,
      {RegrowRule::kFixedDelay, RegrowRule::kActiveRobots, RegrowRule::kHarvestFraction},
      RegrowRuleName);
  spec.regrow_delay = food.Count("regrow_delay", spec.regrow_delay);
  spec.regrow_threshold = food.Count("regrow_threshold", spec.regrow_threshold);
  spec.regrow_slope = food.Number("regrow_slope", spec.regrow_slope);
  spec.regrow_offset = food.Number("regrow_offset", spec.regrow_offset);
  spec.lag_max = food.Count("lag_max", spec.lag_max);
}

void ReadEnergy(const TableReader& energy, ScenarioSpec& spec) {
  energy.CheckKeys({"enabled", "from_generation", "max", "initial", "per_step", "revival",
                    "harvest", "fixed_cost", "death", "refill", "maturity_steps"});
  spec.energy_enabled = energy.Flag("enabled", spec.energy_enabled);
  spec.energy_from_generation = energy.Count("from_generation", spec.energy_from_generation);
  spec.energy_max = energy.Number("max", spec.energy_max);
  spec.energy_initial = energy.Number("initial", spec.energy_initial);
  CheckOrder(energy, "initial", spec.energy_initial, "max", spec.energy_max);
  spec.energy_per_step = energy.Number("per_step", spec.energy_per_step);
  spec.energy_revival = energy.Number("revival", spec.energy_revival);
  spec.harvest = energy.Choice("harvest", spec.harvest,
                               {HarvestMode::kWhole, HarvestMode::kFraction, HarvestMode::kFixedCost},
                               HarvestModeName);
  spec.fixed_cost = energy.Number("fixed_cost", spec.fixed_cost);
  spec.death = energy.Choice("death", spec.death,
                             {DeathRule::kWaitForGenome, DeathRule::kDeafThenListen},
                             DeathRuleName);
  spec.refill = energy.Choice("refill", spec.refill, {RefillRule::kOnRevival, RefillRule::kAtDeath},
                              RefillRuleName);
  spec.energy_maturity_steps = energy.Count("maturity_steps", spec.energy_maturity_steps);
}

void ReadPressure(const TableReader& pressure, ScenarioSpec& spec) {
  pressure.CheckKeys({"start_step", "every", "increment"});
  spec.pressure_start_step = pressure.Step("start_step", spec.pressure_start_step);
  spec.pressure_every = pressure.Count("every", spec.pressure_every);
  spec.pressure_increment = pressure.Count("increment", spec.pressure_increment);
}

void ReadRun(const TableReader& run, ScenarioSpec& spec) {
  run.CheckKeys({"generations", "checkpoint_every", "snapshot_every", "stop_at_extinction"});
  spec.generations = run.Count("generations", spec.generations);
  spec.checkpoint_every = run.Count("checkpoint_every", spec.checkpoint_every);
  spec.snapshot_every = run.Count("snapshot_every", spec.snapshot_every);
  spec.stop_at_extinction = run.Flag("stop_at_extinction", spec.stop_at_extinction);
}

bool UsesInput(const ScenarioSpec& spec, InputGroup group) {
  for (InputGroup used : spec.inputs) {
    if (used == group) return true;
  }
  return false;
}

// The element of controller.inputs that names `group` (null if the inputs are the default).
const toml::node* InputNode(const TableReader& controller, InputGroup group) {
  const toml::node* node = controller.Get("inputs");
  const toml::array* array = node != nullptr ? node->as_array() : nullptr;
  if (array == nullptr) return node;
  for (const toml::node& element : *array) {
    if (element.is_string() && element.as_string()->get() == InputGroupName(group)) {
      return &element;
    }
  }
  return node;
}

std::string InputKey(const ScenarioSpec& spec, InputGroup group) {
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    if (spec.inputs[i] == group) return IndexedKey("inputs", i);
  }
  return "inputs";
}

// The tables that the food and energy checks look across.
struct ScenarioTables {
  TableReader controller;
  TableReader food;
  TableReader energy;
  TableReader pressure;
  TableReader run;
};

// Checks between food, energy, pressure, the inputs and the clock. Each error names the key
// whose value needs another one: the key the user set, at its line.
void CheckFoodAndEnergy(const ScenarioTables& t, const ScenarioSpec& spec) {
  constexpr std::string_view kNeedsEnergy = "energy.enabled = true because ";
  if (UsesInput(spec, InputGroup::kFood) && spec.food_count == 0) {
    t.food.Fail(t.food.Get("count"), "count",
                "an integer >= 1, because controller.inputs contains \"food\"");
  }
  if (!spec.energy_enabled) {
    if (UsesInput(spec, InputGroup::kEnergy)) {
      t.controller.Fail(InputNode(t.controller, InputGroup::kEnergy),
                        InputKey(spec, InputGroup::kEnergy),
                        fmt::format("{}the \"energy\" input reads the robot's energy",
                                    kNeedsEnergy));
    }
    if (spec.food_count > 0) {
      t.food.Fail(t.food.Get("count"), "count",
                  fmt::format("{}food without energy is meaningless", kNeedsEnergy));
    }
    if (spec.energy_from_generation > 0) {
      t.energy.Fail(t.energy.Get("from_generation"), "from_generation",
                    fmt::format("{}a free run ends by switching energy on", kNeedsEnergy));
    }
    if (spec.harvest != HarvestMode::kWhole) {
      t.energy.Fail(t.energy.Get("harvest"), "harvest",
                    fmt::format("{}a harvest gains energy", kNeedsEnergy));
    }
    if (spec.death != DeathRule::kWaitForGenome) {
      t.energy.Fail(t.energy.Get("death"), "death",
                    fmt::format("{}robots die when their energy runs out", kNeedsEnergy));
    }
    if (spec.refill != RefillRule::kOnRevival) {
      t.energy.Fail(t.energy.Get("refill"), "refill",
                    fmt::format("{}only a robot that ran out of energy is refilled", kNeedsEnergy));
    }
    if (spec.energy_maturity_steps > 0) {
      t.energy.Fail(t.energy.Get("maturity_steps"), "maturity_steps",
                    fmt::format("{}only a robot that ran out of energy revives", kNeedsEnergy));
    }
  }
  if (spec.energy_from_generation >= spec.generations) {
    if (BlameOther(t.energy.Get("from_generation"), t.run.Get("generations"))) {
      t.run.Fail(t.run.Get("generations"), "generations",
                 fmt::format("an integer > energy.from_generation ({})",
                             spec.energy_from_generation));
    }
    t.energy.Fail(t.energy.Get("from_generation"), "from_generation",
                  fmt::format("an integer < run.generations ({})", spec.generations));
  }
  if (spec.fixed_cost > 0.0 && spec.harvest != HarvestMode::kFixedCost) {
    // Like clock.period_drift: a cost that no harvest pays would be silently ignored.
    t.energy.Fail(t.energy.Get("fixed_cost"), "fixed_cost",
                  "0 unless energy.harvest is \"fixed_cost\"");
  }
  if (spec.regrow == RegrowRule::kHarvestFraction && spec.harvest == HarvestMode::kWhole) {
    t.food.Fail(t.food.Get("regrow"), "regrow",
                "energy.harvest = \"fraction\" or \"fixed_cost\" because \"harvest_fraction\" "
                "regrows by the amount harvested");
  }
  if (spec.pressure_start_step > 0 && spec.regrow != RegrowRule::kHarvestFraction) {
    t.pressure.Fail(t.pressure.Get("start_step"), "start_step",
                    "food.regrow = \"harvest_fraction\" because pressure raises food.lag_max");
  }
  if (spec.death == DeathRule::kDeafThenListen &&
      spec.generation_mode != GenerationMode::kAsynchronous) {
    t.energy.Fail(t.energy.Get("death"), "death",
                  "clock.mode = \"asynchronous\" because each robot's clock restarts at its "
                  "death");
  }
}

// [reality_gap] (docs/model.md, "two_suns_real"). Each effect must be able to act: a value that
// the run would silently ignore is an error, like clock.period_drift on synchronous clocks.
void ReadRealityGap(const TableReader& gap, ScenarioSpec& spec) {
  gap.CheckKeys({"binary_proximity_below", "dropout_per_minute", "dropout_contact_factor",
                 "dropout_steps", "sun_update_every", "sun_delay"});
  RealityGapSpec& g = spec.gap;
  g.binary_proximity_below = gap.Number("binary_proximity_below", g.binary_proximity_below);
  g.dropout_per_minute = gap.Number("dropout_per_minute", g.dropout_per_minute);
  g.dropout_contact_factor = gap.Number("dropout_contact_factor", g.dropout_contact_factor);
  g.dropout_steps = gap.Count("dropout_steps", g.dropout_steps);
  g.sun_update_every = gap.Count("sun_update_every", g.sun_update_every);
  g.sun_delay = gap.Count("sun_delay", g.sun_delay);
  if (g.binary_proximity_below > 0.0 && !UsesInput(spec, InputGroup::kProximity)) {
    gap.Fail(gap.Get("binary_proximity_below"), "binary_proximity_below",
             "0 unless controller.inputs contains \"proximity\"");
  }
  if (g.dropout_per_minute > 0.0) {
    const toml::node* rate = gap.Get("dropout_per_minute");
    if (spec.seconds_per_step == 0.0) {
      gap.Fail(rate, "dropout_per_minute", "0 unless clock.seconds_per_step > 0 (a rate per minute)");
    }
    if (spec.radio_radius == 0.0) {
      gap.Fail(rate, "dropout_per_minute", "0 unless medea.radio_radius > 0");
    }
    const double highest = 60.0 / spec.seconds_per_step / g.dropout_contact_factor;
    if (g.dropout_per_minute > highest) {
      gap.Fail(rate, "dropout_per_minute",
               fmt::format("a number <= {} (one dropout per step, in contact too)",
                           TomlFloatText(highest)));
    }
  }
  if (g.sun_update_every > 0 && !UsesInput(spec, InputGroup::kSun)) {
    gap.Fail(gap.Get("sun_update_every"), "sun_update_every",
             "0 unless controller.inputs contains \"sun\"");
  }
  if (g.sun_delay > g.sun_update_every) {
    if (BlameOther(gap.Get("sun_delay"), gap.Get("sun_update_every"))) {
      gap.Fail(gap.Get("sun_update_every"), "sun_update_every",
               fmt::format("an integer >= reality_gap.sun_delay ({})", g.sun_delay));
    }
    gap.Fail(gap.Get("sun_delay"), "sun_delay",
             fmt::format("an integer <= reality_gap.sun_update_every ({})", g.sun_update_every));
  }
}

// What the (1+1) algorithms need of the rest: the proximity sensors (the fitness reads them), no
// energy (a robot never dies) and the common clock (every evaluation lasts the same).
void CheckOnePlusOne(const TableReader& top, const ScenarioSpec& spec) {
  if (spec.algorithm == AlgorithmKind::kMedea) return;
  const std::string because =
      fmt::format("because algorithm.kind is {}", TomlStringText(AlgorithmKindName(spec.algorithm)));
  const TableReader controller = top.Table("controller");
  if (!UsesInput(spec, InputGroup::kProximity)) {
    controller.Fail(controller.Get("inputs"), "inputs",
                    fmt::format("a list containing \"proximity\", {} (its fitness reads them)", because));
  }
  const TableReader energy = top.Table("energy");
  if (spec.energy_enabled) {
    energy.Fail(energy.Get("enabled"), "enabled", fmt::format("false, {}", because));
  }
  const TableReader clock = top.Table("clock");
  if (spec.generation_mode != GenerationMode::kSynchronous) {
    clock.Fail(clock.Get("mode"), "mode", fmt::format("\"synchronous\", {}", because));
  }
}

ScenarioSpec ReadScenario(const toml::table& root, const ScenarioSource& source,
                          std::string_view name) {
  const TableReader top(&root, "", "the top level", name);
  top.CheckKeys({"name", "world", "robots", "controller", "algorithm", "medea", "one_plus_one",
                 "clock", "sun", "food", "energy", "pressure", "run", "reality_gap"});
  ScenarioSpec spec;
  spec.name = top.String("name", spec.name);
  ReadWorld(top.Table("world"), source, name, spec);
  ReadRobots(top.Table("robots"), spec);
  const ScenarioTables tables{top.Table("controller"), top.Table("food"), top.Table("energy"),
                              top.Table("pressure"), top.Table("run")};
  ReadController(tables.controller, spec);
  ReadAlgorithm(top, spec);
  ReadClock(top.Table("clock"), spec);
  const TableReader sun = top.Table("sun");
  ReadSun(sun, spec);
  CheckSunInput(sun, spec);
  ReadFood(tables.food, spec);
  ReadEnergy(tables.energy, spec);
  ReadPressure(tables.pressure, spec);
  ReadRun(tables.run, spec);
  ReadRealityGap(top.Table("reality_gap"), spec);
  CheckFoodAndEnergy(tables, spec);
  CheckOnePlusOne(top, spec);
  return spec;
}

}  // namespace

Result<ScenarioSpec> ParseScenario(const ScenarioSource& source) {
  // Nodes without a source path are reported as overrides, so a parsed file must have a name.
  const std::string_view name = source.name.empty() ? kUnnamedSource : source.name;
  try {
    toml::table root = ParseToml(source.text, name);
    for (const std::string& assignment : source.overrides) ApplyOverride(root, assignment);
    return ReadScenario(root, source, name);
  } catch (const ScenarioError& error) {
    return Error{error.what()};
  }
}

}  // namespace medea
