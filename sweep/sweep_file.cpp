#include "sweep/sweep_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>

#include "runs/scenario_files.h"
#include "scenario/scenario_text.h"
#include "scenario/toml_describe.h"

// Errors are thrown as SweepError inside this file and caught once, in ParseSweep, as the
// scenario parser does; each names the file and line of the offending node.

static_assert(TOML_EXCEPTIONS, "the sweep parser expects toml++ to report errors by throwing");

namespace medea {
namespace {

constexpr std::int64_t kMaxRangeValues = 1'000'000;
constexpr std::int64_t kMaxSeeds = 1'000'000;

class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string Where(const std::string& path, const toml::node& node) {
  const toml::source_region& source = node.source();
  if (source.begin.line == 0) return path;
  return fmt::format("{}:{}", path, source.begin.line);
}

std::string Describe(const toml::node& node) { return DescribeTomlNode(node); }

[[noreturn]] void Fail(const std::string& path, const toml::node& node, const std::string& key,
                       const std::string& expected) {
  throw SweepError(fmt::format("{}: {}: expected {}, got {}", Where(path, node), key, expected,
                               Describe(node)));
}

void CheckKeys(const std::string& path, const toml::table& table, const std::string& prefix,
               const std::set<std::string>& allowed) {
  std::string names;
  for (const std::string& name : allowed) names += (names.empty() ? "" : ", ") + name;
  for (const auto& [key, node] : table) {
    if (allowed.count(std::string(key.str())) == 0) {
      throw SweepError(fmt::format("{}: {}{}: unknown key; expected one of {}", Where(path, node),
                                   prefix, key.str(), names));
    }
  }
}

bool IsDottedKey(std::string_view key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || (c == '.' && key[i - 1] != '.');
    if (!ok) return false;
  }
  return true;
}

AxisValue ValueOf(const std::string& path, const toml::node& node, const std::string& key) {
  switch (node.type()) {
    case toml::node_type::string: {
      const std::string& s = node.as_string()->get();
      return {TomlStringText(s), s};
    }
    case toml::node_type::integer: {
      const std::string text = fmt::format("{}", node.as_integer()->get());
      return {text, text};
    }
    case toml::node_type::floating_point: {
      const std::string text = TomlFloatText(node.as_floating_point()->get());
      return {text, text};
    }
    case toml::node_type::boolean: {
      const std::string text = node.as_boolean()->get() ? "true" : "false";
      return {text, text};
    }
    default: Fail(path, node, key, "a number, a string or a boolean");
  }
}

double NumberOf(const std::string& path, const toml::node& node, const std::string& key) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point(); f && std::isfinite(f->get())) return f->get();
  Fail(path, node, key, "a finite number");
}

std::vector<AxisValue> RangeValues(const std::string& path, const toml::node& node,
                                   const std::string& key) {
  const toml::table* range = node.as_table();
  if (!range) Fail(path, node, key, "a table { from = A, to = B, step = S }");
  CheckKeys(path, *range, key + ".", {"from", "step", "to"});
  for (const char* part : {"from", "to", "step"}) {
    if (!range->contains(part)) {
      throw SweepError(fmt::format("{}: {}: expected a table {{ from = A, to = B, step = S }}, "
                                   "got no {}", Where(path, node), key, part));
    }
  }
  const toml::node& from_node = *range->get("from");
  const toml::node& to_node = *range->get("to");
  const toml::node& step_node = *range->get("step");
  const double from = NumberOf(path, from_node, key + ".from");
  const double to = NumberOf(path, to_node, key + ".to");
  const double step = NumberOf(path, step_node, key + ".step");
  if (!(step > 0)) Fail(path, step_node, key + ".step", "a number > 0");
  if (to < from) Fail(path, to_node, key + ".to", fmt::format("a number >= from ({})", Describe(from_node)));
  // A small tolerance so that 0.1-steps reach their end despite rounding.
  const double span = (to - from) / step;
  if (span + 1 > kMaxRangeValues) Fail(path, step_node, key + ".step", "a range of at most 1000000 values");
  const std::int64_t count = static_cast<std::int64_t>(std::floor(span + 1e-9)) + 1;
  const bool integers = from_node.is_integer() && to_node.is_integer() && step_node.is_integer();
  std::vector<AxisValue> values;
  for (std::int64_t i = 0; i < count; ++i) {
    if (integers) {
      const std::string text = fmt::format("{}", from_node.as_integer()->get() +
                                                     i * step_node.as_integer()->get());
      values.push_back({text, text});
    } else {
      const std::string text = TomlFloatText(from + static_cast<double>(i) * step);
      values.push_back({text, text});
    }
  }
  return values;
}

SweepAxis ParseAxis(const std::string& path, const toml::node& node, std::size_t index) {
  const std::string name = fmt::format("axis[{}]", index);
  const toml::table* table = node.as_table();
  if (!table) Fail(path, node, name, "a table with key and values or range");
  CheckKeys(path, *table, name + ".", {"key", "range", "values"});
  SweepAxis axis;
  const toml::node* key = table->get("key");
  if (!key) throw SweepError(fmt::format("{}: {}.key: expected a dotted scenario key, got nothing", Where(path, node), name));
  if (!key->is_string() || !IsDottedKey(key->as_string()->get())) {
    Fail(path, *key, name + ".key", "a dotted scenario key such as \"robots.count\"");
  }
  axis.key = key->as_string()->get();
  const toml::node* values = table->get("values");
  const toml::node* range = table->get("range");
  if ((values == nullptr) == (range == nullptr)) {
    throw SweepError(fmt::format("{}: {}: expected one of values = [...] or range = {{ from, to, step }}, got {}",
                                 Where(path, node), axis.key, values ? "both" : "neither"));
  }
  if (values) {
    const toml::array* array = values->as_array();
    if (!array || array->empty()) Fail(path, *values, axis.key, "a non-empty array of values");
    for (const toml::node& v : *array) axis.values.push_back(ValueOf(path, v, axis.key));
  } else {
    axis.values = RangeValues(path, *range, axis.key);
  }
  std::set<std::string> seen;
  for (const AxisValue& v : axis.values) {
    if (!seen.insert(v.plain).second) {
      Fail(path, values ? *values : *range, axis.key, fmt::format("distinct values ({} repeats)", v.plain));
    }
  }
  return axis;
}

std::vector<std::uint64_t> ParseSeeds(const std::string& path, const toml::node& node) {
  const toml::table* table = node.as_table();
  if (!table) Fail(path, node, "seeds", "a table with count (and first) or list");
  CheckKeys(path, *table, "seeds.", {"count", "first", "list"});
  const toml::node* count = table->get("count");
  const toml::node* first = table->get("first");
  const toml::node* list = table->get("list");
  std::vector<std::uint64_t> seeds;
  if (list) {
    if (count || first) Fail(path, count ? *count : *first, "seeds", "either list or count and first, not both");
    const toml::array* array = list->as_array();
    if (!array || array->empty()) Fail(path, *list, "seeds.list", "a non-empty array of integers >= 0");
    std::set<std::uint64_t> seen;
    for (const toml::node& v : *array) {
      if (!v.is_integer() || v.as_integer()->get() < 0) Fail(path, v, "seeds.list", "an integer >= 0");
      const auto seed = static_cast<std::uint64_t>(v.as_integer()->get());
      if (!seen.insert(seed).second) Fail(path, v, "seeds.list", "distinct seeds");
      seeds.push_back(seed);
    }
    return seeds;
  }
  if (!count) throw SweepError(fmt::format("{}: seeds: expected count or list, got neither", Where(path, node)));
  if (!count->is_integer() || count->as_integer()->get() < 1 || count->as_integer()->get() > kMaxSeeds) {
    Fail(path, *count, "seeds.count", "an integer from 1 to 1000000");
  }
  std::int64_t start = 1;
  if (first) {
    if (!first->is_integer() || first->as_integer()->get() < 0) Fail(path, *first, "seeds.first", "an integer >= 0");
    start = first->as_integer()->get();
  }
  for (std::int64_t i = 0; i < count->as_integer()->get(); ++i) seeds.push_back(static_cast<std::uint64_t>(start + i));
  return seeds;
}

std::string Resolve(const std::string& sweep_path, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  const std::filesystem::path base = std::filesystem::path(sweep_path).parent_path();
  return (base / p).lexically_normal().string();
}

SweepSpec Convert(const toml::table& root, const std::string& path) {
  CheckKeys(path, root, "", {"axis", "generations", "out", "scenario", "seeds"});
  SweepSpec spec;
  spec.path = path;
  const toml::node* scenario = root.get("scenario");
  if (!scenario) throw SweepError(fmt::format("{}: scenario: expected the base scenario's path, got nothing", path));
  if (!scenario->is_string() || scenario->as_string()->get().empty()) Fail(path, *scenario, "scenario", "a path (a string)");
  spec.scenario_as_written = scenario->as_string()->get();
  spec.scenario_path = Resolve(path, spec.scenario_as_written);
  const toml::node* out = root.get("out");
  if (!out) throw SweepError(fmt::format("{}: out: expected the output directory, got nothing", path));
  if (!out->is_string() || out->as_string()->get().empty()) Fail(path, *out, "out", "a path (a string)");
  spec.out_as_written = out->as_string()->get();
  spec.out_dir = Resolve(path, spec.out_as_written);
  if (const toml::node* g = root.get("generations")) {
    if (!g->is_integer() || g->as_integer()->get() < 1 ||
        g->as_integer()->get() > std::numeric_limits<std::uint32_t>::max()) {
      Fail(path, *g, "generations", "an integer >= 1");
    }
    spec.generations = static_cast<std::uint32_t>(g->as_integer()->get());
  }
  if (const toml::node* seeds = root.get("seeds")) {
    spec.seeds = ParseSeeds(path, *seeds);
  } else {
    throw SweepError(fmt::format("{}: seeds: expected a table with count (and first) or list, got nothing", path));
  }
  if (const toml::node* axes = root.get("axis")) {
    const toml::array* array = axes->as_array();
    if (!array) Fail(path, *axes, "axis", "an array of tables ([[axis]] sections)");
    std::set<std::string> keys;
    for (std::size_t i = 0; i < array->size(); ++i) {
      SweepAxis axis = ParseAxis(path, (*array)[i], i);
      if (!keys.insert(axis.key).second) Fail(path, (*array)[i], axis.key, "each key on one axis only");
      spec.axes.push_back(std::move(axis));
    }
  }
  return spec;
}

std::string SafeDirText(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '=' || c == ',' || c == '+' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

}  // namespace

Result<SweepSpec> ParseSweep(const std::string& text, const std::string& path) {
  try {
    toml::table root;
    try {
      root = toml::parse(text, path);
    } catch (const toml::parse_error& error) {
      const toml::source_position& begin = error.source().begin;
      return Error{fmt::format("{}:{}:{}: {}", path, begin.line, begin.column, error.description())};
    }
    return Convert(root, path);
  } catch (const SweepError& error) {
    return Error{error.what()};
  }
}

Result<SweepSpec> LoadSweepFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Error{text.error()};
  return ParseSweep(*text, path);
}

std::uint64_t PointCount(const SweepSpec& spec) {
  std::uint64_t count = 1;
  for (const SweepAxis& axis : spec.axes) count *= axis.values.size();
  return count;
}

namespace {

// "key=value,key=value" for the values a point takes.
std::string Label(const SweepSpec& spec, const std::vector<std::size_t>& value_index) {
  std::string label;
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (a > 0) label += ',';
    label += fmt::format("{}={}", spec.axes[a].key, spec.axes[a].values[value_index[a]].plain);
  }
  return label;
}

}  // namespace

std::string RunDirName(const SweepSpec& spec, std::uint64_t point,
                       const std::vector<std::size_t>& value_index, std::uint64_t seed) {
  const std::size_t width = fmt::format("{}", PointCount(spec) - 1).size();
  const std::string label = Label(spec, value_index);
  const std::string point_dir = label.empty() ? fmt::format("{:0{}}", point, width)
                                              : fmt::format("{:0{}}-{}", point, width, SafeDirText(label));
  return fmt::format("runs/{}/seed-{}", point_dir, seed);
}

std::vector<SweepRun> ExpandRuns(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  const std::uint64_t points = PointCount(spec);
  runs.reserve(points * spec.seeds.size());
  for (std::uint64_t p = 0; p < points; ++p) {
    std::vector<std::size_t> value_index(spec.axes.size());
    std::uint64_t rest = p;
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      value_index[a] = rest % spec.axes[a].values.size();
      rest /= spec.axes[a].values.size();
    }
    for (std::size_t s = 0; s < spec.seeds.size(); ++s) {
      SweepRun run;
      run.index = runs.size();
      run.point = p;
      run.value_index = value_index;
      run.seed = spec.seeds[s];
      run.dir = RunDirName(spec, p, value_index, run.seed);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::string PointLabel(const SweepSpec& spec, const SweepRun& run) {
  return Label(spec, run.value_index);
}

namespace {

std::vector<std::string> AxisOverrides(const SweepSpec& spec, const SweepRun& run) {
  std::vector<std::string> overrides;
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    overrides.push_back(spec.axes[a].key + "=" + spec.axes[a].values[run.value_index[a]].toml);
  }
  return overrides;
}

}  // namespace

std::vector<std::string> RunOverrides(const SweepSpec& spec, const SweepRun& run) {
  std::vector<std::string> overrides = AxisOverrides(spec, run);
  // What `medea run --generations G` adds.
  if (spec.generations) overrides.push_back(fmt::format("run.generations={}", *spec.generations));
  return overrides;
}

std::vector<std::string> RunArguments(const SweepSpec& spec, const SweepRun& run,
                                      const std::string& run_dir) {
  std::vector<std::string> args = {"run", spec.scenario_path, "--seed", fmt::format("{}", run.seed),
                                   "--out", run_dir, "--quiet"};
  for (const std::string& override : AxisOverrides(spec, run)) {
    args.push_back("--set");
    args.push_back(override);
  }
  if (spec.generations) {
    args.push_back("--generations");
    args.push_back(fmt::format("{}", *spec.generations));
  }
  return args;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

std::string PointsCsv(const SweepSpec& spec, const std::vector<SweepRun>& runs) {
  std::string csv = "run,point";
  for (const SweepAxis& axis : spec.axes) csv += fmt::format(",{}", CsvField(axis.key));
  csv += ",seed,dir\n";
  for (const SweepRun& run : runs) {
    csv += fmt::format("{},{}", run.index, run.point);
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      csv += fmt::format(",{}", CsvField(spec.axes[a].values[run.value_index[a]].plain));
    }
    csv += fmt::format(",{},{}\n", run.seed, CsvField(run.dir));
  }
  return csv;
}

}  // namespace medea
