// Scenario files -> ScenarioSpec -> canonical text (src/scenario, docs/scenario_format.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario_parse.h"
#include "scenario/scenario_text.h"

namespace medea {
namespace {

const std::string kSourceDir = MEDEA_SOURCE_DIR;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The smallest valid scenario body: the default inputs use the sun, so a sun is required.
const std::string kSun = "[sun]\npositions = [[974.0, 265.0]]\n";

// An in-memory file system for world.map.
struct FakeFiles {
  std::map<std::string, std::string> files;
  ScenarioFileLoader Loader() const {
    return [this](const std::string& path) -> Result<std::string> {
      auto it = files.find(path);
      if (it == files.end()) return Error{"cannot open " + path + ": no such file"};
      return it->second;
    };
  }
};

Result<ScenarioSpec> Parse(const std::string& text, const std::vector<std::string>& overrides = {},
                           const ScenarioFileLoader& loader = {}) {
  ScenarioSource source;
  source.text = text;
  source.name = "dir/test.toml";
  source.overrides = overrides;
  source.load_file = loader;
  return ParseScenario(source);
}

std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {},
                    const ScenarioFileLoader& loader = {}) {
  Result<ScenarioSpec> result = Parse(text, overrides, loader);
  REQUIRE_FALSE(result.ok());
  return result.error();
}

ScenarioSpec SpecOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  Result<ScenarioSpec> result = Parse(text, overrides);
  INFO(result.error());
  REQUIRE(result.ok());
  return result.value();
}

TEST_CASE("shipped two_suns.toml parses with the study's values") {
  const std::string text = ReadFile(kSourceDir + "/scenarios/two_suns.toml");
  ScenarioSource source;
  source.text = text;
  source.name = "scenarios/two_suns.toml";
  Result<ScenarioSpec> result = ParseScenario(source);
  INFO(result.error());
  REQUIRE(result.ok());
  const ScenarioSpec& s = result.value();
  CHECK(s.name == "two_suns");
  CHECK(s.width == 1024.0);
  CHECK(s.height == 530.0);
  CHECK(s.obstacles.empty());
  CHECK(s.robot_count == 100);
  CHECK(s.robot_radius == 2.5);
  CHECK(s.sensor_range == 64.0);
  CHECK(s.v_max == 2.0);
  CHECK(s.w_max_deg == 30.0);
  CHECK(s.hidden == 5);
  CHECK(s.inputs == std::vector<InputGroup>{InputGroup::kProximity, InputGroup::kSun});
  CHECK(s.lifetime == 400);
  CHECK(s.radio_radius == 32.0);
  CHECK(s.sigma_initial == 0.1);
  CHECK(s.sigma_min == 0.01);
  CHECK(s.sigma_max == 0.5);
  CHECK(s.alpha == 0.35);
  CHECK(s.selection == SelectionMethod::kRandom);
  CHECK(s.weight_bounds);
  CHECK(s.generation_mode == GenerationMode::kSynchronous);
  CHECK(s.period_drift == 0.0);
  CHECK(s.sun_positions == std::vector<Vec2>{{974.0, 265.0}, {50.0, 265.0}});
  CHECK(s.sun_switch_every_generations == 50);
  CHECK(s.generations == 150);
  CHECK(s.checkpoint_every == 0);
}

TEST_CASE("shipped obstacles map loads its 14 segments through world.map") {
  const std::string text = "[world]\nmap = \"maps/obstacles.toml\"\n" + kSun;
  ScenarioSource source;
  source.text = text;
  source.name = "scenarios/x.toml";
  std::string asked;
  source.load_file = [&](const std::string& path) -> Result<std::string> {
    asked = path;
    return ReadFile(kSourceDir + "/scenarios/" + path);
  };
  Result<ScenarioSpec> result = ParseScenario(source);
  INFO(result.error());
  REQUIRE(result.ok());
  CHECK(asked == "maps/obstacles.toml");
  REQUIRE(result->obstacles.size() == 14);
  CHECK(result->obstacles.front() == ObstacleSegment{{54.0, 48.0}, {84.0, 93.0}, 11.0});
  CHECK(result->obstacles.back() == ObstacleSegment{{754.0, 183.0}, {887.0, 78.0}, 11.0});
}

// ---- Shipped scenario files ------------------------------------------------------------------

// Parses a file of the source tree (path relative to it), resolving world.map relative to the
// file as the CLI does.
Result<ScenarioSpec> ParseShipped(const std::string& path) {
  const std::string text = ReadFile(kSourceDir + "/" + path);
  const std::filesystem::path dir = std::filesystem::path(kSourceDir) / path;
  ScenarioSource source;
  source.text = text;
  source.name = path;
  source.load_file = [dir](const std::string& map) -> Result<std::string> {
    std::ifstream in(dir.parent_path() / map, std::ios::binary);
    if (!in.good()) return Error{"cannot open " + map};
    std::ostringstream content;
    content << in.rdbuf();
    return content.str();
  };
  return ParseScenario(source);
}

ScenarioSpec Shipped(const std::string& path) {
  Result<ScenarioSpec> result = ParseShipped(path);
  INFO(result.error());
  REQUIRE(result.ok());
  return result.value();
}

// Every scenario file shipped: scenarios/*.toml and scenarios/golden/*.toml (maps/ holds maps).
std::vector<std::string> ShippedScenarioPaths() {
  std::vector<std::string> paths;
  for (const char* dir : {"scenarios", "scenarios/golden"}) {
    const std::filesystem::path root = std::filesystem::path(kSourceDir) / dir;
    if (!std::filesystem::is_directory(root)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(root)) {
      if (entry.is_regular_file() && entry.path().extension() == ".toml") {
        paths.push_back(std::string(dir) + "/" + entry.path().filename().string());
      }
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::uint32_t InputCount(const ScenarioSpec& spec) {
  std::uint32_t count = 0;
  for (InputGroup group : spec.inputs) {
    switch (group) {
      case InputGroup::kProximity: count += 8; break;
      case InputGroup::kSun: count += 2; break;
      case InputGroup::kFood: count += 2; break;
      case InputGroup::kEnergy: count += 1; break;
    }
  }
  return count;
}

// docs/model.md, "Weight counts": (n_in + 1) x hidden + (hidden + 1) x n_out, or (n_in + 1) x n_out
// without hidden layer.
std::uint32_t WeightCount(const ScenarioSpec& spec, std::uint32_t outputs) {
  const std::uint32_t inputs = InputCount(spec);
  if (spec.hidden == 0) return (inputs + 1) * outputs;
  return (inputs + 1) * spec.hidden + (spec.hidden + 1) * outputs;
}

// What every scenario of the study shares (docs/model.md, "Scenarios").
void CheckStudyDefaults(const ScenarioSpec& s) {
  CHECK(s.width == 1024.0);
  CHECK(s.height == 530.0);
  CHECK(s.robot_radius == 2.5);
  CHECK(s.sensor_range == 64.0);
  CHECK(s.v_max == 2.0);
  CHECK(s.w_max_deg == 30.0);
  CHECK(s.hidden == 5);
  CHECK(s.lifetime == 400);
  CHECK(s.sigma_initial == 0.1);
  CHECK(s.sigma_min == 0.01);
  CHECK(s.sigma_max == 0.5);
  CHECK(s.alpha == 0.35);
}

TEST_CASE("every shipped scenario file parses and round-trips through its canonical text") {
  const std::vector<std::string> paths = ShippedScenarioPaths();
  for (const char* expected :
       {"scenarios/two_suns.toml", "scenarios/free_run_then_energy.toml", "scenarios/commons.toml",
        "scenarios/commons_fixed_cost.toml", "scenarios/commons_kin_tournament.toml",
        "scenarios/commons_increasing_pressure.toml", "scenarios/commons_global_radio.toml",
        "scenarios/two_suns_real.toml", "scenarios/two_suns_real_r10.toml",
        "scenarios/one_plus_one_online.toml", "scenarios/one_plus_one_restart.toml"}) {
    CHECK(std::find(paths.begin(), paths.end(), expected) != paths.end());
  }
  for (const std::string& path : paths) {
    INFO(path);
    const ScenarioSpec spec = Shipped(path);
    const std::string canonical = CanonicalScenarioText(spec);
    CHECK(SpecOf(canonical) == spec);
  }
}

TEST_CASE("shipped free_run_then_energy.toml has the values docs/model.md gives") {
  const ScenarioSpec s = Shipped("scenarios/free_run_then_energy.toml");
  CheckStudyDefaults(s);
  CHECK(s.name == "free_run_then_energy");
  CHECK(s.obstacles.size() == 14);
  CHECK(s.robot_count == 100);
  CHECK(s.radio_radius == 32.0);
  CHECK(s.generations == 150);
  CHECK(s.generation_mode == GenerationMode::kSynchronous);
  CHECK(s.weight_bounds);
  CHECK(s.sun_positions.empty());
  CHECK(s.inputs ==
        std::vector<InputGroup>{InputGroup::kProximity, InputGroup::kFood, InputGroup::kEnergy});
  CHECK(InputCount(s) == 11);
  CHECK(s.harvest == HarvestMode::kWhole);  // so 2 outputs
  CHECK(WeightCount(s, 2) == 72);
  CHECK(s.food_count == 2000);
  CHECK(s.food_value == 100.0);
  CHECK(s.food_radius == 5.0);
  CHECK(s.regrow == RegrowRule::kActiveRobots);
  CHECK(s.regrow_delay == 400);
  CHECK(s.regrow_threshold == 50);
  CHECK(s.regrow_slope == 72.0);
  CHECK(s.regrow_offset == -3200.0);
  CHECK(s.energy_enabled);
  CHECK(s.energy_from_generation == 75);
  CHECK(s.energy_max == 400.0);
  CHECK(s.energy_initial == 100.0);  // the study's configuration, below the maximum
  CHECK(s.energy_per_step == 1.0);
  CHECK(s.energy_revival == 500.0);
  CHECK(s.death == DeathRule::kWaitForGenome);
  CHECK(s.refill == RefillRule::kOnRevival);
  CHECK(s.energy_maturity_steps == 0);
  CHECK(s.pressure_start_step == 0);
  CHECK_FALSE(s.stop_at_extinction);
}

TEST_CASE("shipped commons.toml has the values docs/model.md gives") {
  const ScenarioSpec s = Shipped("scenarios/commons.toml");
  CheckStudyDefaults(s);
  CHECK(s.name == "commons");
  CHECK(s.obstacles.size() == 14);
  CHECK(s.robot_count == 100);
  CHECK(s.radio_radius == 32.0);
  CHECK(s.generations == 1000);
  CHECK(s.generation_mode == GenerationMode::kAsynchronous);
  CHECK(s.period_drift == 0.0);
  CHECK_FALSE(s.weight_bounds);
  CHECK(s.selection == SelectionMethod::kRandom);
  CHECK(s.sun_positions.empty());
  CHECK(s.inputs ==
        std::vector<InputGroup>{InputGroup::kProximity, InputGroup::kFood, InputGroup::kEnergy});
  CHECK(s.harvest == HarvestMode::kFraction);  // the third output h
  CHECK(WeightCount(s, 3) == 78);
  CHECK(s.food_count == 800);
  CHECK(s.food_value == 50.0);
  CHECK(s.food_radius == 5.0);
  CHECK(s.regrow == RegrowRule::kHarvestFraction);
  CHECK(s.lag_max == 25);
  CHECK(s.energy_enabled);
  CHECK(s.energy_from_generation == 0);
  CHECK(s.energy_max == 800.0);
  CHECK(s.energy_initial == 100.0);
  CHECK(s.energy_per_step == 1.0);
  CHECK(s.energy_revival == 400.0);  // one lifetime's worth, not the maximum
  CHECK(s.fixed_cost == 0.0);
  CHECK(s.death == DeathRule::kDeafThenListen);
  CHECK(s.refill == RefillRule::kAtDeath);
  CHECK(s.energy_maturity_steps == 410);  // revival + 10
  CHECK(s.pressure_start_step == 0);
  CHECK_FALSE(s.stop_at_extinction);
}

TEST_CASE("shipped commons variants differ from commons.toml only in their variant's keys") {
  ScenarioSpec expected = Shipped("scenarios/commons.toml");
  SECTION("fixed cost") {
    expected.name = "commons_fixed_cost";
    expected.harvest = HarvestMode::kFixedCost;
    expected.fixed_cost = 0.0;
    CHECK(Shipped("scenarios/commons_fixed_cost.toml") == expected);
  }
  SECTION("kin tournament") {
    expected.name = "commons_kin_tournament";
    expected.selection = SelectionMethod::kKinTournament;
    expected.tournament_size = 3;
    const ScenarioSpec s = Shipped("scenarios/commons_kin_tournament.toml");
    CHECK(s == expected);
    CHECK(WeightCount(s, 3) == 78);
  }
  SECTION("increasing pressure") {
    expected.name = "commons_increasing_pressure";
    expected.pressure_start_step = 400000;
    expected.pressure_every = 4000;
    expected.pressure_increment = 80;
    expected.generations = 3000;
    expected.stop_at_extinction = true;
    const ScenarioSpec s = Shipped("scenarios/commons_increasing_pressure.toml");
    CHECK(s == expected);
    CHECK(s.lag_max == 25);
    // Pressure starts after the 1000 generations of commons and the run is long enough to go on.
    CHECK(std::uint64_t{s.lifetime} * 1000 == s.pressure_start_step);
    CHECK(std::uint64_t{s.lifetime} * s.generations > s.pressure_start_step);
  }
  SECTION("global radio") {
    expected.name = "commons_global_radio";
    expected.radio_radius = 1200.0;
    const ScenarioSpec s = Shipped("scenarios/commons_global_radio.toml");
    CHECK(s == expected);
    CHECK(s.radio_radius > std::hypot(s.width, s.height));
  }
}

TEST_CASE("shipped two_suns_real.toml has the values docs/model.md gives") {
  const ScenarioSpec s = Shipped("scenarios/two_suns_real.toml");
  CHECK(s.width == 280.0);
  CHECK(s.height == 230.0);
  CHECK(s.obstacles.empty());
  CHECK(s.robot_count == 20);
  CHECK(s.robot_radius == 3.5);
  CHECK(s.hidden == 0);
  CHECK(WeightCount(s, 2) == 22);
  CHECK(s.radio_radius == 20.0);
  CHECK(s.sigma_initial == 0.1);
  CHECK(s.sigma_min == 0.05);
  CHECK(s.sigma_max == 0.4);
  CHECK(s.max_list_size == 17);
  CHECK(s.restart_after_inactive_generations == 5);
  CHECK(s.generation_mode == GenerationMode::kAsynchronous);
  CHECK(s.lifetime == 400);
  CHECK(s.seconds_per_step == 0.2);
  // About 40 minutes, the sun moved once, after about 25.
  const double minutes = s.generations * s.lifetime * s.seconds_per_step / 60.0;
  CHECK(minutes == Approx(40.0));
  CHECK(s.sun_positions.size() == 2);
  CHECK(s.sun_switch_every_generations * 2 > s.generations);
  CHECK(s.sun_switch_every_generations * s.lifetime * s.seconds_per_step / 60.0 ==
        Approx(25.0).epsilon(0.05));
  // Every effect of the reality gap is on.
  CHECK(s.gap.binary_proximity_below == 1.0);
  CHECK(s.gap.dropout_per_minute == 0.05);
  CHECK(s.gap.dropout_contact_factor > 1.0);
  CHECK(s.gap.sun_update_every > 1);
  CHECK(s.gap.sun_delay > 0);
  ScenarioSpec r10 = Shipped("scenarios/two_suns_real_r10.toml");
  CHECK(r10.radio_radius == 10.0);
  r10.name = s.name;
  r10.radio_radius = s.radio_radius;
  CHECK(r10 == s);
}

TEST_CASE("map obstacles are appended after inline ones") {
  FakeFiles fs;
  fs.files["m.toml"] = "[[obstacle]]\na = [1, 2]\nb = [3, 4]\n";
  const std::string text =
      "[world]\nmap = \"m.toml\"\n[[world.obstacle]]\na = [5, 6]\nb = [7, 8]\nthickness = 3\n" +
      kSun;
  Result<ScenarioSpec> result = Parse(text, {}, fs.Loader());
  INFO(result.error());
  REQUIRE(result.ok());
  REQUIRE(result->obstacles.size() == 2);
  CHECK(result->obstacles[0] == ObstacleSegment{{5, 6}, {7, 8}, 3.0});
  CHECK(result->obstacles[1] == ObstacleSegment{{1, 2}, {3, 4}, 10.0});  // default thickness
}

TEST_CASE("defaults apply when a table is missing") {
  const ScenarioSpec s = SpecOf("name = \"x\"\n[medea]\nlifetime = 7\n" + kSun);
  ScenarioSpec expected;
  expected.name = std::string("x");  // a char* here trips a GCC 12 -Wrestrict false positive
  expected.lifetime = 7;
  expected.sun_positions = {{974.0, 265.0}};
  CHECK(s == expected);
}

TEST_CASE("integers are accepted where numbers are expected") {
  const ScenarioSpec s = SpecOf("[world]\nwidth = 2000\n" + kSun);
  CHECK(s.width == 2000.0);
}

TEST_CASE("an empty file is an error: the default inputs need a sun") {
  CHECK(ErrorOf("") ==
        "dir/test.toml: sun.positions: expected a non-empty list of [x, y] points, because "
        "controller.inputs contains \"sun\", got nothing");
}

TEST_CASE("the algorithm: an unknown kind lists the known ones, another's key is refused") {
  const std::string kOnePlusOne =
      "[controller]\nhidden = 0\ninputs = [\"proximity\"]\n"
      "[algorithm]\nkind = \"one_plus_one_online\"\n";
  CHECK(ErrorOf(kSun + "[algorithm]\nkind = \"one_plus_two\"\n") ==
        "dir/test.toml:4: algorithm.kind: expected one of \"medea\", \"one_plus_one_online\", "
        "\"one_plus_one_restart_online\", got \"one_plus_two\"");
  CHECK(ErrorOf(kOnePlusOne + "[medea]\nradio_radius = 32.0\n") ==
        "dir/test.toml:7: medea.radio_radius: expected no [medea] table, because algorithm.kind "
        "is \"one_plus_one_online\", got 32.0");
  CHECK(ErrorOf(kSun + "[one_plus_one]\np_reevaluate = 0.5\n") ==
        "dir/test.toml:4: one_plus_one.p_reevaluate: expected no [one_plus_one] table, because "
        "algorithm.kind is \"medea\", got 0.5");
  CHECK(ErrorOf(kOnePlusOne, {"one_plus_one.recovery_steps=150"}) ==
        "--set: one_plus_one.recovery_steps: expected an integer < "
        "one_plus_one.evaluation_steps (150), got 150");
  const std::string certain = ErrorOf(kOnePlusOne + "[one_plus_one]\np_reevaluate = 1.0\n");
  INFO(certain);
  CHECK(certain.starts_with("dir/test.toml:7: one_plus_one.p_reevaluate: expected a number in [0, "));
  CHECK(ErrorOf(kOnePlusOne + "[energy]\nenabled = true\n") ==
        "dir/test.toml:7: energy.enabled: expected false, because algorithm.kind is "
        "\"one_plus_one_online\", got true");
  CHECK(ErrorOf(kOnePlusOne + "[clock]\nmode = \"asynchronous\"\n") ==
        "dir/test.toml:7: clock.mode: expected \"synchronous\", because algorithm.kind is "
        "\"one_plus_one_online\", got \"asynchronous\"");
  const ScenarioSpec spec = SpecOf(kOnePlusOne + "[one_plus_one]\nevaluation_steps = 60\n");
  CHECK(spec.algorithm == AlgorithmKind::kOnePlusOneOnline);
  CHECK(spec.lifetime == 60);
  CHECK(spec.radio_radius == 0.0);
}

TEST_CASE("errors name file, line, key and expectation") {
  SECTION("unknown key lists the valid keys of its table") {
    CHECK(ErrorOf(kSun + "[medea]\nradios = 3\n") ==
          "dir/test.toml:4: medea.radios: expected a key of [medea] (one of lifetime, "
          "radio_radius, sigma_initial, sigma_min, sigma_max, alpha, selection, tournament_size, "
          "max_list_size, weight_bounds, restart_after_inactive_generations), got unknown key "
          "\"radios\"");
  }
  SECTION("unknown top-level table") {
    CHECK(ErrorOf(kSun + "[robot]\ncount = 3\n") ==
          "dir/test.toml:3: robot: expected a key of the top level (one of name, world, robots, "
          "controller, algorithm, medea, one_plus_one, clock, sun, food, energy, pressure, run, "
          "reality_gap), got unknown key \"robot\"");
  }
  SECTION("unknown key in an obstacle") {
    CHECK(ErrorOf(kSun + "[[world.obstacle]]\na = [1, 2]\nb = [3, 4]\nthick = 2\n") ==
          "dir/test.toml:6: world.obstacle[0].thick: expected a key of [[world.obstacle]] (one "
          "of a, b, thickness), got unknown key \"thick\"");
  }
  SECTION("wrong type") {
    CHECK(ErrorOf(kSun + "[robots]\nradius = \"big\"\n") ==
          "dir/test.toml:4: robots.radius: expected a number in (0, 1000000], got \"big\"");
  }
  SECTION("a double where an integer is expected") {
    CHECK(ErrorOf(kSun + "[robots]\ncount = 10.0\n") ==
          "dir/test.toml:4: robots.count: expected an integer >= 1, got 10.0");
  }
  SECTION("integer out of uint32 range") {
    CHECK(ErrorOf(kSun + "[run]\ngenerations = 4294967296\n") ==
          "dir/test.toml:4: run.generations: expected an integer <= 4294967295, got 4294967296");
  }
  SECTION("out of range") {
    CHECK(ErrorOf(kSun + "[medea]\nradio_radius = -3\n") ==
          "dir/test.toml:4: medea.radio_radius: expected a number in [0, 2000000], got -3");
    CHECK(ErrorOf(kSun + "[robots]\nw_max_deg = 181\n") ==
          "dir/test.toml:4: robots.w_max_deg: expected a number in (0, 180], got 181");
    CHECK(ErrorOf(kSun + "[medea]\nalpha = 1.0\n") ==
          "dir/test.toml:4: medea.alpha: expected a number in [0, 1), got 1.0");
    CHECK(ErrorOf(kSun + "[world]\nwidth = inf\n") ==
          "dir/test.toml:4: world.width: expected a number in (0, 1000000], got inf");
    CHECK(ErrorOf(kSun + "[robots]\ncount = 0\n") ==
          "dir/test.toml:4: robots.count: expected an integer >= 1, got 0");
  }
  SECTION("sigma ordering") {
    CHECK(ErrorOf(kSun + "[medea]\nsigma_min = 0.2\n") ==
          "dir/test.toml:4: medea.sigma_min: expected a number <= medea.sigma_initial (0.1), "
          "got 0.2");
    CHECK(ErrorOf(kSun + "[medea]\nsigma_min = 0.3\nsigma_initial = 0.2\n") ==
          "dir/test.toml:5: medea.sigma_initial: expected a number >= medea.sigma_min (0.3), "
          "got 0.2");
    CHECK(ErrorOf(kSun + "[medea]\nsigma_max = 0.05\n") ==
          "dir/test.toml:4: medea.sigma_max: expected a number >= medea.sigma_initial (0.1), "
          "got 0.05");
    CHECK(ErrorOf(kSun + "[medea]\nsigma_min = 0\n") ==
          "dir/test.toml:4: medea.sigma_min: expected a number in (0, 1000000000], got 0");
  }
  SECTION("bad enum string") {
    CHECK(ErrorOf(kSun + "[medea]\nselection = \"tournament\"\n") ==
          "dir/test.toml:4: medea.selection: expected one of \"random\", \"kin_tournament\", "
          "got \"tournament\"");
    CHECK(ErrorOf(kSun + "[clock]\nmode = \"sync\"\n") ==
          "dir/test.toml:4: clock.mode: expected one of \"synchronous\", \"asynchronous\", got "
          "\"sync\"");
  }
  SECTION("bad inputs name") {
    CHECK(ErrorOf(kSun + "[controller]\ninputs = [\"proximity\", \"smell\"]\n") ==
          "dir/test.toml:4: controller.inputs[1]: expected one of \"proximity\", \"sun\", "
          "\"food\", \"energy\", got \"smell\"");
  }
  SECTION("empty inputs") {
    CHECK(ErrorOf(kSun + "[controller]\ninputs = []\n") ==
          "dir/test.toml:4: controller.inputs: expected a non-empty list of input names (one of "
          "\"proximity\", \"sun\", \"food\", \"energy\"), got []");
  }
  SECTION("duplicated input") {
    CHECK(ErrorOf(kSun + "[controller]\ninputs = [\"sun\", \"sun\"]\n") ==
          "dir/test.toml:4: controller.inputs[1]: expected an input not listed before, got "
          "\"sun\"");
  }
  SECTION("sun missing when inputs use it") {
    CHECK(ErrorOf("[sun]\npositions = []\n") ==
          "dir/test.toml:2: sun.positions: expected a non-empty list of [x, y] points, because "
          "controller.inputs contains \"sun\", got []");
    CHECK(SpecOf("[controller]\ninputs = [\"proximity\"]\n").sun_positions.empty());
  }
  SECTION("sun outside the arena") {
    CHECK(ErrorOf("[world]\nwidth = 100\n[sun]\npositions = [[50, 50], [150, 3]]\n") ==
          "dir/test.toml:4: sun.positions[1]: expected an [x, y] point inside the 100.0 x 530.0 "
          "arena, got [150, 3]");
  }
  SECTION("bad point") {
    CHECK(ErrorOf(kSun + "[[world.obstacle]]\na = [1, 2, 3]\nb = [3, 4]\n") ==
          "dir/test.toml:4: world.obstacle[0].a: expected an [x, y] pair of numbers, got [1, 2, "
          "3]");
    CHECK(ErrorOf(kSun + "[[world.obstacle]]\na = [1, 2]\n") ==
          "dir/test.toml:3: world.obstacle[0].b: expected an [x, y] pair of numbers, got nothing");
  }
  SECTION("a table given as a value") {
    CHECK(ErrorOf("robots = 3\n" + kSun) == "dir/test.toml:1: robots: expected a table, got 3");
  }
  SECTION("period_drift > 0 with synchronous generations") {
    CHECK(ErrorOf(kSun + "[clock]\nperiod_drift = 0.1\n") ==
          "dir/test.toml:4: clock.period_drift: expected 0 when clock.mode is \"synchronous\", "
          "got 0.1");
    const ScenarioSpec s = SpecOf(kSun + "[clock]\nmode = \"asynchronous\"\nperiod_drift = 0.1\n");
    CHECK(s.generation_mode == GenerationMode::kAsynchronous);
    CHECK(s.period_drift == 0.1);
  }
  SECTION("TOML syntax error gives line, column and toml++'s description") {
    const std::string error = ErrorOf(kSun + "[robots]\ncount = = 3\n");
    CHECK_THAT(error, Catch::StartsWith("dir/test.toml:4:9: "));
    CHECK(error.size() > std::string("dir/test.toml:4:9: ").size());
  }
}

TEST_CASE("map file errors name the map file") {
  FakeFiles fs;
  const std::string text = "[world]\nmap = \"maps/m.toml\"\n" + kSun;
  SECTION("missing map file: the loader's error under world.map") {
    CHECK(ErrorOf(text, {}, fs.Loader()) ==
          "dir/test.toml:2: world.map: cannot open maps/m.toml: no such file");
  }
  SECTION("no loader") {
    CHECK(ErrorOf(text) ==
          "dir/test.toml:2: world.map: expected no map file (this scenario source cannot load "
          "files), got \"maps/m.toml\"");
  }
  SECTION("unknown key in a map file") {
    fs.files["maps/m.toml"] = "description = \"d\"\n[[obstacle]]\na = [1, 2]\nb = [3, 4]\nc = 1\n";
    CHECK(ErrorOf(text, {}, fs.Loader()) ==
          "dir/maps/m.toml:5: obstacle[0].c: expected a key of [[obstacle]] (one of a, b, "
          "thickness), got unknown key \"c\"");
  }
  SECTION("unknown top-level key in a map file") {
    fs.files["maps/m.toml"] = "width = 3\n";
    CHECK(ErrorOf(text, {}, fs.Loader()) ==
          "dir/maps/m.toml:1: width: expected a key of a map file (one of description, "
          "obstacle), got unknown key \"width\"");
  }
  SECTION("bad value in a map file") {
    fs.files["maps/m.toml"] = "[[obstacle]]\na = [1, 2]\nb = [3, 4]\nthickness = 0\n";
    CHECK(ErrorOf(text, {}, fs.Loader()) ==
          "dir/maps/m.toml:4: obstacle[0].thickness: expected a number in (0, 1000000], got 0");
  }
  SECTION("syntax error in a map file") {
    fs.files["maps/m.toml"] = "[[obstacle]\n";
    CHECK_THAT(ErrorOf(text, {}, fs.Loader()), Catch::StartsWith("dir/maps/m.toml:1:"));
  }
}

// ---- Food, energy, pressure -------------------------------------------------------------------

// A valid energy scenario to which the checks below add or change one key at a time.
const std::string kEnergy = "[controller]\ninputs = [\"proximity\"]\n[energy]\nenabled = true\n";

TEST_CASE("food, energy and pressure keys") {
  SECTION("defaults") {
    const ScenarioSpec s = SpecOf(kSun);
    const ScenarioSpec defaults;
    CHECK(s.food_count == 0);
    CHECK_FALSE(s.energy_enabled);
    CHECK(s.regrow == defaults.regrow);
    CHECK(s.harvest == defaults.harvest);
    CHECK(s.death == defaults.death);
    CHECK(s.refill == RefillRule::kOnRevival);
    CHECK(s.energy_maturity_steps == 0);
    CHECK(s.pressure_start_step == 0);
    CHECK_FALSE(s.stop_at_extinction);
  }
  SECTION("every key") {
    const ScenarioSpec s = SpecOf(
        "[controller]\ninputs = [\"food\", \"energy\", \"proximity\"]\n"
        "[clock]\nmode = \"asynchronous\"\n"
        "[food]\ncount = 7\nradius = 1.5\nvalue = 20\nregrow = \"harvest_fraction\"\n"
        "regrow_delay = 9\nregrow_threshold = 0\nregrow_slope = -2.5\nregrow_offset = 11\n"
        "lag_max = 30\n"
        "[energy]\nenabled = true\nfrom_generation = 3\nmax = 90\ninitial = 90\nper_step = 0\n"
        "revival = 100\nharvest = \"fixed_cost\"\nfixed_cost = 4.5\n"
        "death = \"deaf_then_listen\"\nrefill = \"at_death\"\nmaturity_steps = 7\n"
        "[pressure]\nstart_step = 9000000000\nevery = 5\nincrement = 0\n"
        "[run]\ngenerations = 4\nstop_at_extinction = true\n");
    CHECK(s.inputs ==
          std::vector<InputGroup>{InputGroup::kFood, InputGroup::kEnergy, InputGroup::kProximity});
    CHECK(s.food_count == 7);
    CHECK(s.food_radius == 1.5);
    CHECK(s.food_value == 20.0);
    CHECK(s.regrow == RegrowRule::kHarvestFraction);
    CHECK(s.regrow_delay == 9);
    CHECK(s.regrow_threshold == 0);
    CHECK(s.regrow_slope == -2.5);
    CHECK(s.regrow_offset == 11.0);
    CHECK(s.lag_max == 30);
    CHECK(s.energy_enabled);
    CHECK(s.energy_from_generation == 3);
    CHECK(s.energy_max == 90.0);
    CHECK(s.energy_initial == 90.0);
    CHECK(s.energy_per_step == 0.0);
    CHECK(s.energy_revival == 100.0);
    CHECK(s.harvest == HarvestMode::kFixedCost);
    CHECK(s.fixed_cost == 4.5);
    CHECK(s.death == DeathRule::kDeafThenListen);
    CHECK(s.refill == RefillRule::kAtDeath);
    CHECK(s.energy_maturity_steps == 7);
    CHECK(s.pressure_start_step == 9000000000ULL);
    CHECK(s.pressure_every == 5);
    CHECK(s.pressure_increment == 0);
    CHECK(s.generations == 4);
    CHECK(s.stop_at_extinction);
  }
  SECTION("the regrow rules") {
    CHECK(SpecOf(kEnergy + "[food]\nregrow = \"fixed\"\n").regrow == RegrowRule::kFixedDelay);
    CHECK(SpecOf(kEnergy + "[food]\nregrow = \"active_robots\"\n").regrow ==
          RegrowRule::kActiveRobots);
  }
  SECTION("overrides reach the new tables") {
    const ScenarioSpec s =
        SpecOf(kEnergy, {"food.count=5", "food.lag_max=200", "energy.harvest=fraction",
                         "pressure.start_step=10", "food.regrow=harvest_fraction"});
    CHECK(s.food_count == 5);
    CHECK(s.lag_max == 200);
    CHECK(s.harvest == HarvestMode::kFraction);
    CHECK(s.pressure_start_step == 10);
  }
}

TEST_CASE("food, energy and pressure errors") {
  SECTION("unknown keys") {
    CHECK(ErrorOf(kEnergy + "[food]\nlag = 3\n") ==
          "dir/test.toml:6: food.lag: expected a key of [food] (one of count, radius, value, "
          "regrow, regrow_delay, regrow_threshold, regrow_slope, regrow_offset, lag_max), got "
          "unknown key \"lag\"");
    CHECK(ErrorOf(kEnergy + "maximum = 3\n") ==
          "dir/test.toml:5: energy.maximum: expected a key of [energy] (one of enabled, "
          "from_generation, max, initial, per_step, revival, harvest, fixed_cost, death, refill, "
          "maturity_steps), got "
          "unknown key \"maximum\"");
    CHECK(ErrorOf(kEnergy + "[pressure]\nstart = 3\n") ==
          "dir/test.toml:6: pressure.start: expected a key of [pressure] (one of start_step, "
          "every, increment), got unknown key \"start\"");
    CHECK(ErrorOf(kEnergy + "[run]\nstop = true\n") ==
          "dir/test.toml:6: run.stop: expected a key of [run] (one of generations, "
          "checkpoint_every, snapshot_every, stop_at_extinction), got unknown key \"stop\"");
  }
  SECTION("values out of range") {
    CHECK(ErrorOf(kEnergy + "[food]\ncount = -1\n") ==
          "dir/test.toml:6: food.count: expected an integer >= 0, got -1");
    CHECK(ErrorOf(kEnergy + "[food]\nradius = 0\n") ==
          "dir/test.toml:6: food.radius: expected a number in (0, 1000000], got 0");
    CHECK(ErrorOf(kEnergy + "[food]\nvalue = -5.0\n") ==
          "dir/test.toml:6: food.value: expected a number in (0, 1000000000], got -5.0");
    CHECK(ErrorOf(kEnergy + "[food]\nregrow_delay = 0\n") ==
          "dir/test.toml:6: food.regrow_delay: expected an integer >= 1, got 0");
    CHECK(ErrorOf(kEnergy + "[food]\nregrow_slope = nan\n") ==
          "dir/test.toml:6: food.regrow_slope: expected a number in [-1000000000, 1000000000], got nan");
    CHECK(ErrorOf(kEnergy + "[food]\nlag_max = 0\n") ==
          "dir/test.toml:6: food.lag_max: expected an integer >= 1, got 0");
    CHECK(ErrorOf(kEnergy + "max = 0\n") ==
          "dir/test.toml:5: energy.max: expected a number in (0, 1000000000], got 0");
    CHECK(ErrorOf(kEnergy + "initial = 0\n") ==
          "dir/test.toml:5: energy.initial: expected a number in (0, 1000000000], got 0");
    CHECK(ErrorOf(kEnergy + "initial = 401\n") ==
          "dir/test.toml:5: energy.initial: expected a number <= energy.max (400.0), got 401");
    CHECK(ErrorOf(kEnergy + "max = 100\n") ==
          "dir/test.toml:5: energy.max: expected a number >= energy.initial (400.0), got 100");
    CHECK(ErrorOf(kEnergy + "per_step = -1\n") ==
          "dir/test.toml:5: energy.per_step: expected a number in [0, 1000000000], got -1");
    CHECK(ErrorOf(kEnergy + "revival = 0\n") ==
          "dir/test.toml:5: energy.revival: expected a number in (0, 1000000000], got 0");
    CHECK(ErrorOf(kEnergy + "maturity_steps = -1\n") ==
          "dir/test.toml:5: energy.maturity_steps: expected an integer >= 0, got -1");
    CHECK(ErrorOf(kEnergy + "maturity_steps = 4294967296\n") ==
          "dir/test.toml:5: energy.maturity_steps: expected an integer <= 4294967295, got "
          "4294967296");
    CHECK(ErrorOf(kEnergy + "maturity_steps = 410.0\n") ==
          "dir/test.toml:5: energy.maturity_steps: expected an integer >= 0, got 410.0");
    CHECK(ErrorOf(kSun + "[energy]\nenabled = 1\n") ==
          "dir/test.toml:4: energy.enabled: expected true or false, got 1");
    CHECK(ErrorOf(kEnergy + "[pressure]\nstart_step = -1\n") ==
          "dir/test.toml:6: pressure.start_step: expected an integer >= 0, got -1");
    CHECK(ErrorOf(kEnergy + "[pressure]\nevery = 0\n") ==
          "dir/test.toml:6: pressure.every: expected an integer >= 1, got 0");
    CHECK(ErrorOf(kEnergy + "[run]\nstop_at_extinction = \"yes\"\n") ==
          "dir/test.toml:6: run.stop_at_extinction: expected true or false, got \"yes\"");
  }
  SECTION("bad enum strings") {
    CHECK(ErrorOf(kEnergy + "[food]\nregrow = \"never\"\n") ==
          "dir/test.toml:6: food.regrow: expected one of \"fixed\", \"active_robots\", "
          "\"harvest_fraction\", got \"never\"");
    CHECK(ErrorOf(kEnergy + "harvest = \"all\"\n") ==
          "dir/test.toml:5: energy.harvest: expected one of \"whole\", \"fraction\", "
          "\"fixed_cost\", got \"all\"");
    CHECK(ErrorOf(kEnergy + "death = \"final\"\n") ==
          "dir/test.toml:5: energy.death: expected one of \"wait_for_genome\", "
          "\"deaf_then_listen\", got \"final\"");
    CHECK(ErrorOf(kEnergy + "refill = \"later\"\n") ==
          "dir/test.toml:5: energy.refill: expected one of \"on_revival\", \"at_death\", got "
          "\"later\"");
  }
  SECTION("the ends of the maturity range") {
    CHECK(SpecOf(kEnergy + "maturity_steps = 0\n").energy_maturity_steps == 0);
    CHECK(SpecOf(kEnergy + "maturity_steps = 4294967295\n").energy_maturity_steps ==
          4294967295U);
    CHECK(SpecOf(kEnergy + "refill = \"on_revival\"\n").refill == RefillRule::kOnRevival);
  }
  SECTION("the food input needs food") {
    CHECK(ErrorOf(kSun + "[controller]\ninputs = [\"food\"]\n") ==
          "dir/test.toml: food.count: expected an integer >= 1, because controller.inputs "
          "contains \"food\", got nothing");
    CHECK(ErrorOf("[controller]\ninputs = [\"food\"]\n[food]\ncount = 0\n") ==
          "dir/test.toml:4: food.count: expected an integer >= 1, because controller.inputs "
          "contains \"food\", got 0");
  }
  SECTION("energy features need energy.enabled = true") {
    CHECK(ErrorOf(kSun + "[controller]\ninputs = [\"sun\", \"energy\"]\n") ==
          "dir/test.toml:4: controller.inputs[1]: expected energy.enabled = true because the "
          "\"energy\" input reads the robot's energy, got \"energy\"");
    CHECK(ErrorOf(kSun + "[food]\ncount = 2000\n") ==
          "dir/test.toml:4: food.count: expected energy.enabled = true because food without "
          "energy is meaningless, got 2000");
    CHECK(ErrorOf(kSun + "[energy]\nenabled = false\nfrom_generation = 75\n") ==
          "dir/test.toml:5: energy.from_generation: expected energy.enabled = true because a "
          "free run ends by switching energy on, got 75");
    CHECK(ErrorOf(kSun + "[energy]\nharvest = \"fraction\"\n") ==
          "dir/test.toml:4: energy.harvest: expected energy.enabled = true because a harvest "
          "gains energy, got \"fraction\"");
    CHECK(ErrorOf(kSun + "[clock]\nmode = \"asynchronous\"\n[energy]\n"
                         "death = \"deaf_then_listen\"\n") ==
          "dir/test.toml:6: energy.death: expected energy.enabled = true because robots die "
          "when their energy runs out, got \"deaf_then_listen\"");
    CHECK(ErrorOf(kSun + "[energy]\nrefill = \"at_death\"\n") ==
          "dir/test.toml:4: energy.refill: expected energy.enabled = true because only a robot "
          "that ran out of energy is refilled, got \"at_death\"");
    CHECK(ErrorOf(kSun + "[energy]\nmaturity_steps = 410\n") ==
          "dir/test.toml:4: energy.maturity_steps: expected energy.enabled = true because only "
          "a robot that ran out of energy revives, got 410");
    CHECK(ErrorOf(kSun, {"food.count=10"}) ==
          "--set: food.count: expected energy.enabled = true because food without energy is "
          "meaningless, got 10");
  }
  SECTION("the free run ends within the run") {
    CHECK(ErrorOf(kEnergy + "from_generation = 150\n") ==
          "dir/test.toml:5: energy.from_generation: expected an integer < run.generations "
          "(150), got 150");
    CHECK(SpecOf(kEnergy + "from_generation = 149\n").energy_from_generation == 149);
  }
  SECTION("a fixed cost needs the fixed-cost harvest") {
    CHECK(ErrorOf(kEnergy + "harvest = \"fraction\"\nfixed_cost = 5\n") ==
          "dir/test.toml:6: energy.fixed_cost: expected 0 unless energy.harvest is "
          "\"fixed_cost\", got 5");
  }
  SECTION("harvest_fraction regrowth needs a partial harvest") {
    CHECK(ErrorOf(kEnergy + "[food]\nregrow = \"harvest_fraction\"\n") ==
          "dir/test.toml:6: food.regrow: expected energy.harvest = \"fraction\" or "
          "\"fixed_cost\" because \"harvest_fraction\" regrows by the amount harvested, got "
          "\"harvest_fraction\"");
  }
  SECTION("pressure needs harvest_fraction regrowth") {
    CHECK(ErrorOf(kEnergy + "[pressure]\nstart_step = 400000\n") ==
          "dir/test.toml:6: pressure.start_step: expected food.regrow = \"harvest_fraction\" "
          "because pressure raises food.lag_max, got 400000");
  }
  SECTION("deaf_then_listen needs asynchronous generations") {
    CHECK(ErrorOf(kEnergy + "death = \"deaf_then_listen\"\n") ==
          "dir/test.toml:5: energy.death: expected clock.mode = \"asynchronous\" because each "
          "robot's clock restarts at its death, got \"deaf_then_listen\"");
  }
}

TEST_CASE("overrides") {
  SECTION("change values") {
    const ScenarioSpec s = SpecOf(kSun + "[medea]\nradio_radius = 32\n",
                                  {"medea.radio_radius=64", "medea.selection=\"kin_tournament\""});
    CHECK(s.radio_radius == 64.0);
    CHECK(s.selection == SelectionMethod::kKinTournament);
  }
  SECTION("can add keys and tables") {
    const ScenarioSpec s = SpecOf(kSun, {"robots.count = 80", "sun.switch_every_generations=5"});
    CHECK(s.robot_count == 80);
    CHECK(s.sun_switch_every_generations == 5);
  }
  SECTION("a value that is not TOML is a bare string") {
    const ScenarioSpec s = SpecOf(kSun, {"medea.selection=kin_tournament", "name=my run"});
    CHECK(s.selection == SelectionMethod::kKinTournament);
    CHECK(s.name == "my run");
  }
  SECTION("arrays") {
    const ScenarioSpec s =
        SpecOf(kSun, {"sun.positions=[[1, 2], [3.5, 4]]", "controller.inputs=[\"sun\"]"});
    CHECK(s.sun_positions == std::vector<Vec2>{{1, 2}, {3.5, 4}});
    CHECK(s.inputs == std::vector<InputGroup>{InputGroup::kSun});
  }
  SECTION("are validated like file values") {
    CHECK(ErrorOf(kSun, {"medea.radio_radius=-3"}) ==
          "--set: medea.radio_radius: expected a number in [0, 2000000], got -3");
    CHECK(ErrorOf(kSun + "[medea]\nradio_radius = 32\n", {"medea.radio_radius=-3"}) ==
          "--set: medea.radio_radius: expected a number in [0, 2000000], got -3");
    CHECK(ErrorOf(kSun, {"robots.count=many"}) ==
          "--set: robots.count: expected an integer >= 1, got \"many\"");
    CHECK(ErrorOf(kSun, {"clock.period_drift=0.2"}) ==
          "--set: clock.period_drift: expected 0 when clock.mode is \"synchronous\", got 0.2");
  }
  SECTION("unknown key is an error") {
    CHECK_THAT(ErrorOf(kSun, {"medea.radios=64"}),
               Catch::StartsWith("--set: medea.radios: expected a key of [medea] (one of "));
    CHECK_THAT(ErrorOf(kSun, {"medea.radios.x=1"}),
               Catch::StartsWith("--set: medea.radios: expected a key of [medea]"));
    CHECK_THAT(ErrorOf(kSun, {"robot.count=1"}),
               Catch::StartsWith("--set: robot: expected a key of the top level"));
  }
  SECTION("malformed override") {
    CHECK(ErrorOf(kSun, {"robots.count"}) ==
          "--set: expected dotted.key=value, got \"robots.count\"");
    CHECK(ErrorOf(kSun, {"robots..count=3"}) ==
          "--set: robots..count: expected a dotted key of bare names, got \"robots..count\"");
    CHECK(ErrorOf(kSun + "[robots]\ncount = 3\n", {"robots.count.x=3"}) ==
          "--set: robots.count: expected a table to hold robots.count.x, got 3");
  }
  SECTION("a check across keys names the one given with --set, not the file's") {
    const std::string sigmas = kSun + "[medea]\nsigma_initial = 0.1\nsigma_min = 0.01\nsigma_max = 0.5\n";
    CHECK(ErrorOf(sigmas, {"medea.sigma_min=0.2"}) ==
          "--set: medea.sigma_min: expected a number <= medea.sigma_initial (0.1), got 0.2");
    CHECK(ErrorOf(sigmas, {"medea.sigma_min=0.6"}) ==
          "--set: medea.sigma_min: expected a number <= medea.sigma_max (0.5), got 0.6");
    CHECK(ErrorOf(sigmas, {"medea.sigma_initial=0.6"}) ==
          "--set: medea.sigma_initial: expected a number <= medea.sigma_max (0.5), got 0.6");
    CHECK(ErrorOf(sigmas, {"medea.sigma_initial=0.001"}) ==
          "--set: medea.sigma_initial: expected a number >= medea.sigma_min (0.01), got 0.001");
    CHECK(ErrorOf(sigmas, {"medea.sigma_max=0.05"}) ==
          "--set: medea.sigma_max: expected a number >= medea.sigma_initial (0.1), got 0.05");
    // Both from --set, or neither: the larger key, as before.
    CHECK(ErrorOf(kSun, {"medea.sigma_min=0.3", "medea.sigma_initial=0.2"}) ==
          "--set: medea.sigma_initial: expected a number >= medea.sigma_min (0.3), got 0.2");
    const std::string energy = kSun + "[energy]\nenabled = true\nmax = 400\ninitial = 100\n"
                               "from_generation = 75\n";
    CHECK(ErrorOf(energy, {"energy.initial=500"}) ==
          "--set: energy.initial: expected a number <= energy.max (400.0), got 500");
    CHECK(ErrorOf(energy, {"energy.max=50"}) ==
          "--set: energy.max: expected a number >= energy.initial (100.0), got 50");
    CHECK(ErrorOf(energy, {"run.generations=50"}) ==
          "--set: run.generations: expected an integer > energy.from_generation (75), got 50");
    CHECK(ErrorOf(energy + "[run]\ngenerations = 100\n", {"run.generations=50"}) ==
          "--set: run.generations: expected an integer > energy.from_generation (75), got 50");
    CHECK(ErrorOf(energy + "[run]\ngenerations = 50\n") ==
          "dir/test.toml:7: energy.from_generation: expected an integer < run.generations (50), "
          "got 75");
    CHECK(ErrorOf(energy + "[run]\ngenerations = 100\n", {"energy.from_generation=100"}) ==
          "--set: energy.from_generation: expected an integer < run.generations (100), got 100");
    const std::string gap = kSun + "[clock]\nseconds_per_step = 0.2\n[reality_gap]\n"
                            "sun_update_every = 5\nsun_delay = 3\n";
    CHECK(ErrorOf(gap, {"reality_gap.sun_update_every=2"}) ==
          "--set: reality_gap.sun_update_every: expected an integer >= reality_gap.sun_delay (3), "
          "got 2");
    CHECK(ErrorOf(gap, {"reality_gap.sun_delay=6"}) ==
          "--set: reality_gap.sun_delay: expected an integer <= reality_gap.sun_update_every (5), "
          "got 6");
    const std::string one = "[controller]\nhidden = 0\ninputs = [\"proximity\"]\n"
                            "[algorithm]\nkind = \"one_plus_one_online\"\n"
                            "[one_plus_one]\nevaluation_steps = 150\nrecovery_steps = 15\n";
    CHECK(ErrorOf(one, {"one_plus_one.evaluation_steps=10"}) ==
          "--set: one_plus_one.evaluation_steps: expected an integer > "
          "one_plus_one.recovery_steps (15), got 10");
    CHECK(ErrorOf(one + "sigma_min = 0.5\n", {"one_plus_one.sigma_max=0.1"}) ==
          "--set: one_plus_one.sigma_max: expected a number >= one_plus_one.sigma_min (0.5), "
          "got 0.1");
    CHECK(ErrorOf(one + "sigma_max = 0.5\n", {"one_plus_one.sigma_min=0.6"}) ==
          "--set: one_plus_one.sigma_min: expected a number <= one_plus_one.sigma_max (0.5), "
          "got 0.6");
  }
  SECTION("a value with a second key is one bare string") {
    CHECK(ErrorOf(kSun, {"robots.count=3\nradius = 1"}) ==
          "--set: robots.count: expected an integer >= 1, got \"3\\nradius = 1\"");
  }
}

// ---- Canonical text ---------------------------------------------------------------------------

const std::string kGoldenDefaultText = R"(name = "unnamed"

[world]
width = 1024.0
height = 530.0

[[world.obstacle]]
a = [0.5, -1.0]
b = [1e+20, 3.0]
thickness = 10.0

[robots]
count = 100
radius = 2.5
sensor_range = 64.0
v_max = 2.0
w_max_deg = 30.0

[controller]
hidden = 5
inputs = ["proximity", "sun"]

[medea]
lifetime = 400
radio_radius = 32.0
sigma_initial = 0.1
sigma_min = 0.01
sigma_max = 0.5
alpha = 0.35
selection = "random"
tournament_size = 3
max_list_size = 0
weight_bounds = true
restart_after_inactive_generations = 0

[clock]
mode = "synchronous"
period_drift = 0.0

[sun]
positions = [[974.0, 265.0]]
switch_every_generations = 0

[food]
count = 0
radius = 5.0
value = 100.0
regrow = "fixed"
regrow_delay = 400
regrow_threshold = 50
regrow_slope = 72.0
regrow_offset = -3200.0
lag_max = 400

[energy]
enabled = false
from_generation = 0
max = 400.0
initial = 400.0
per_step = 1.0
revival = 500.0
harvest = "whole"
fixed_cost = 0.0
death = "wait_for_genome"

[pressure]
start_step = 0
every = 4000
increment = 80

[run]
generations = 150
checkpoint_every = 0
snapshot_every = 50
stop_at_extinction = false
)";

ScenarioSpec GoldenSpec() {
  ScenarioSpec spec;
  spec.obstacles = {{{0.5, -1.0}, {1e20, 3.0}, 10.0}};
  spec.sun_positions = {{974.0, 265.0}};
  return spec;
}

TEST_CASE("canonical text is byte-stable") {
  CHECK(CanonicalScenarioText(GoldenSpec()) == kGoldenDefaultText);
}

TEST_CASE("canonical text has the keys added after format 1.0 only where they are set") {
  // Logs of scenarios that do not use them keep their bytes (and their scenario hash).
  const std::string two_suns = CanonicalScenarioText(SpecOf(kSun));
  CHECK(two_suns.find("refill") == std::string::npos);
  CHECK(two_suns.find("maturity_steps") == std::string::npos);
  const std::string commons = CanonicalScenarioText(
      SpecOf(kEnergy + "refill = \"at_death\"\nmaturity_steps = 410\n"));
  CHECK(commons.find("\nrefill = \"at_death\"\nmaturity_steps = 410\n") != std::string::npos);
}

TEST_CASE("clock.seconds_per_step is parsed, bounded and written only when set") {
  CHECK(SpecOf(kSun).seconds_per_step == 0.0);
  CHECK(CanonicalScenarioText(SpecOf(kSun)).find("seconds_per_step") == std::string::npos);
  const ScenarioSpec real = SpecOf(kSun + "[clock]\nseconds_per_step = 0.2\n");
  CHECK(real.seconds_per_step == 0.2);
  const std::string text = CanonicalScenarioText(real);
  CHECK(text.find("\nperiod_drift = 0.0\nseconds_per_step = 0.2\n") != std::string::npos);
  CHECK(SpecOf(text) == real);
  CHECK(ErrorOf(kSun + "[clock]\nseconds_per_step = 3601\n") ==
        "dir/test.toml:4: clock.seconds_per_step: expected a number in [0, 3600], got 3601");
  CHECK(ErrorOf(kSun, {"clock.seconds_per_step=-0.2"}) ==
        "--set: clock.seconds_per_step: expected a number in [0, 3600], got -0.2");
}

TEST_CASE("[reality_gap] keys are bounded, must act, and are written only when set") {
  CHECK_FALSE(SpecOf(kSun).gap.Enabled());
  CHECK(CanonicalScenarioText(SpecOf(kSun)).find("reality_gap") == std::string::npos);
  const std::string clock = "[clock]\nseconds_per_step = 0.2\n";
  const ScenarioSpec real = SpecOf(kSun + clock +
                                   "[reality_gap]\nbinary_proximity_below = 1.0\n"
                                   "dropout_per_minute = 0.05\ndropout_contact_factor = 4\n"
                                   "dropout_steps = 25\nsun_update_every = 5\nsun_delay = 3\n");
  CHECK(real.gap.dropout_steps == 25);
  CHECK(real.gap.sun_delay == 3);
  CHECK(SpecOf(CanonicalScenarioText(real)) == real);
  const std::string gap = kSun + clock + "[reality_gap]\n";  // the key is at line 6
  CHECK(ErrorOf(gap + "binary_proximity_below = -1\n") ==
        "dir/test.toml:6: reality_gap.binary_proximity_below: expected a number in [0, 1000000], "
        "got -1");
  CHECK(ErrorOf(gap + "dropout_contact_factor = 0.5\n") ==
        "dir/test.toml:6: reality_gap.dropout_contact_factor: expected a number in [1, 1000000000], "
        "got 0.5");
  CHECK(ErrorOf(gap + "dropout_steps = 0\n") ==
        "dir/test.toml:6: reality_gap.dropout_steps: expected an integer >= 1, got 0");
  CHECK(ErrorOf(gap + "sun_update_every = 2\nsun_delay = 3\n") ==
        "dir/test.toml:7: reality_gap.sun_delay: expected an integer <= "
        "reality_gap.sun_update_every (2), got 3");
  CHECK(ErrorOf(gap + "dropout_per_minute = 301\n") ==
        "dir/test.toml:6: reality_gap.dropout_per_minute: expected a number <= 300.0 (one "
        "dropout per step, in contact too), got 301");
  CHECK(ErrorOf(kSun + "[reality_gap]\ndropout_per_minute = 0.05\n") ==
        "dir/test.toml:4: reality_gap.dropout_per_minute: expected 0 unless "
        "clock.seconds_per_step > 0 (a rate per minute), got 0.05");
  CHECK(ErrorOf(kSun + "[controller]\ninputs = [\"sun\"]\n[reality_gap]\n"
                       "binary_proximity_below = 1\n") ==
        "dir/test.toml:6: reality_gap.binary_proximity_below: expected 0 unless "
        "controller.inputs contains \"proximity\", got 1");
  CHECK(ErrorOf(kSun, {"reality_gap.sun_delay=1"}) ==
        "--set: reality_gap.sun_delay: expected an integer <= reality_gap.sun_update_every (0), "
        "got 1");
}

TEST_CASE("canonical text round-trips the shipped scenario") {
  const std::string text = ReadFile(kSourceDir + "/scenarios/two_suns.toml");
  const ScenarioSpec spec = SpecOf(text);
  const std::string canonical = CanonicalScenarioText(spec);
  CHECK(SpecOf(canonical) == spec);
  CHECK(CanonicalScenarioText(SpecOf(canonical)) == canonical);
}

// Doubles from raw random bits in [lo, hi): all 52 mantissa bits are exercised.
double RandomIn(std::mt19937_64& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + unit * (hi - lo);
}

std::uint32_t RandomCount(std::mt19937_64& rng, std::uint32_t min,
                          std::uint32_t max = 0xffffffffU) {
  switch (rng() % 3) {
    case 0: return min;
    case 1: return max;
    default: return min + static_cast<std::uint32_t>(rng() % 1000);
  }
}

std::string RandomName(std::mt19937_64& rng) {
  const std::vector<std::string> pieces = {"a", "Z", " ", "\"", "\\", "\n", "\t", "\x01",
                                           "\x7f", "é", "☀", "'", "#", "=", "[", "x y"};
  std::string name;
  const std::size_t n = rng() % 8;
  for (std::size_t i = 0; i < n; ++i) name += pieces[rng() % pieces.size()];
  return name;
}

ScenarioSpec RandomSpec(std::mt19937_64& rng) {
  ScenarioSpec s;
  s.name = RandomName(rng);
  s.width = rng() % 4 == 0 ? 1e-300 : RandomIn(rng, 1.0, 1e6);
  s.height = RandomIn(rng, 1.0, 5000.0);
  const std::size_t obstacles = rng() % 4;
  for (std::size_t i = 0; i < obstacles; ++i) {
    s.obstacles.push_back({{RandomIn(rng, -1e3, 1e3), RandomIn(rng, 0, 1e-5)},
                           {static_cast<double>(rng() % 2000), RandomIn(rng, -1e21, 1e21)},
                           RandomIn(rng, 1e-9, 50.0)});
  }
  s.robot_count = RandomCount(rng, 1, 100000);
  s.robot_radius = RandomIn(rng, 1e-3, 10.0);
  s.sensor_range = RandomIn(rng, 1.0, 200.0);
  s.v_max = RandomIn(rng, 0.1, 10.0);
  s.w_max_deg = rng() % 4 == 0 ? 180.0 : RandomIn(rng, 1e-6, 180.0);
  s.hidden = RandomCount(rng, 0, 10000);
  s.lifetime = RandomCount(rng, 1);
  s.radio_radius = rng() % 4 == 0 ? 0.0 : RandomIn(rng, 0.0, 2000.0);
  s.sigma_min = RandomIn(rng, 1e-4, 0.1);
  s.sigma_initial = s.sigma_min + RandomIn(rng, 0.0, 0.3);
  s.sigma_max = rng() % 4 == 0 ? s.sigma_initial : s.sigma_initial + RandomIn(rng, 0.0, 1.0);
  s.alpha = RandomIn(rng, 0.0, 1.0);
  s.selection = rng() % 2 == 0 ? SelectionMethod::kRandom : SelectionMethod::kKinTournament;
  s.tournament_size = RandomCount(rng, 1);
  s.max_list_size = RandomCount(rng, 0);
  s.weight_bounds = rng() % 2 == 0;
  s.restart_after_inactive_generations = RandomCount(rng, 0);
  s.generation_mode = rng() % 2 == 0 ? GenerationMode::kSynchronous : GenerationMode::kAsynchronous;
  s.period_drift =
      s.generation_mode == GenerationMode::kAsynchronous ? RandomIn(rng, 0.0, 0.5) : 0.0;
  const std::size_t suns = 1 + rng() % 3;
  for (std::size_t i = 0; i < suns; ++i) {
    s.sun_positions.push_back({RandomIn(rng, 0.0, s.width), RandomIn(rng, 0.0, s.height)});
  }
  s.sun_switch_every_generations = RandomCount(rng, 0);
  s.generations = RandomCount(rng, 1);
  s.checkpoint_every = RandomCount(rng, 0);
  s.snapshot_every = RandomCount(rng, 0);
  s.stop_at_extinction = rng() % 2 == 0;

  // Food and energy, within the parser's cross-checks (docs/scenario_format.md).
  s.energy_enabled = rng() % 3 != 0;
  s.food_count = s.energy_enabled && rng() % 4 != 0 ? RandomCount(rng, 1, 1000000) : 0;
  s.food_radius = RandomIn(rng, 1e-3, 20.0);
  s.food_value = RandomIn(rng, 1e-3, 1e4);
  s.regrow_delay = RandomCount(rng, 1);
  s.regrow_threshold = RandomCount(rng, 0);
  s.regrow_slope = RandomIn(rng, -1e3, 1e3);
  s.regrow_offset = rng() % 4 == 0 ? -0.0 : RandomIn(rng, -1e5, 1e5);
  s.lag_max = RandomCount(rng, 1);
  s.energy_max = RandomIn(rng, 1e-3, 1e5);
  s.energy_initial = rng() % 4 == 0 ? s.energy_max : RandomIn(rng, 1e-3, s.energy_max);
  s.energy_per_step = rng() % 4 == 0 ? 0.0 : RandomIn(rng, 0.0, 10.0);
  s.energy_revival = RandomIn(rng, 1e-3, 1e5);
  if (s.energy_enabled) {
    s.energy_from_generation = static_cast<std::uint32_t>(rng() % s.generations);
    s.harvest = static_cast<HarvestMode>(rng() % 3);
    s.death = s.generation_mode == GenerationMode::kAsynchronous && rng() % 2 == 0
                  ? DeathRule::kDeafThenListen
                  : DeathRule::kWaitForGenome;
    s.refill = rng() % 2 == 0 ? RefillRule::kAtDeath : RefillRule::kOnRevival;
    s.energy_maturity_steps = rng() % 2 == 0 ? 0 : RandomCount(rng, 1);
  }
  if (s.harvest == HarvestMode::kFixedCost) s.fixed_cost = RandomIn(rng, 0.0, 100.0);
  s.regrow = static_cast<RegrowRule>(rng() % (s.harvest == HarvestMode::kWhole ? 2 : 3));
  if (s.regrow == RegrowRule::kHarvestFraction && rng() % 2 == 0) {
    s.pressure_start_step = rng() % 2 == 0 ? 1 + rng() % 1000000 : 1000000000000000ULL;
  }
  s.pressure_every = RandomCount(rng, 1);
  s.pressure_increment = RandomCount(rng, 0);

  // Inputs: a random non-empty ordering of the groups this spec can feed.
  std::vector<InputGroup> groups = {InputGroup::kProximity, InputGroup::kSun};
  if (s.food_count > 0) groups.push_back(InputGroup::kFood);
  if (s.energy_enabled) groups.push_back(InputGroup::kEnergy);
  std::shuffle(groups.begin(), groups.end(), rng);
  groups.resize(1 + rng() % groups.size());
  s.inputs = groups;
  return s;
}

TEST_CASE("canonical text round-trips randomised specs") {
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 2000; ++i) {
    const ScenarioSpec spec = RandomSpec(rng);
    const std::string text = CanonicalScenarioText(spec);
    INFO(text);
    Result<ScenarioSpec> parsed = Parse(text);
    INFO(parsed.error());
    REQUIRE(parsed.ok());
    REQUIRE(parsed.value() == spec);
    REQUIRE(CanonicalScenarioText(parsed.value()) == text);
  }
}

TEST_CASE("float text reads back as a TOML float") {
  CHECK(TomlFloatText(1024.0) == "1024.0");
  CHECK(TomlFloatText(0.1) == "0.1");
  CHECK(TomlFloatText(-0.0) == "-0.0");
  CHECK(TomlFloatText(1e20) == "1e+20");
  CHECK(TomlFloatText(5e-324) == "5e-324");
}

TEST_CASE("scenario text hash is FNV-1a 64") {
  CHECK(ScenarioTextHash("") == 0xcbf29ce484222325ULL);
  CHECK(ScenarioTextHash("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(ScenarioTextHash(kGoldenDefaultText) == ScenarioTextHash(CanonicalScenarioText(GoldenSpec())));
}

}  // namespace
}  // namespace medea
