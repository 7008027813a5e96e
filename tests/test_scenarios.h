// Scenario specs built in code for engine tests, and a loader for the shipped scenario files.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario_parse.h"
#include "scenario/scenario_spec.h"

namespace medea::testing {

// two_suns as in scenarios/two_suns.toml, small enough for fast tests.
inline ScenarioSpec SmallTwoSuns(std::uint32_t robots = 20, std::uint32_t generations = 4) {
  ScenarioSpec spec;
  spec.name = "test_two_suns";
  spec.robot_count = robots;
  spec.generations = generations;
  spec.lifetime = 100;
  spec.sun_positions = {{974.0, 265.0}, {50.0, 265.0}};
  spec.sun_switch_every_generations = 2;
  return spec;
}

// SmallTwoSuns in a small arena, dense enough to live through a few generations (an extinct
// swarm takes no snapshots): 30 robots in 400 x 300 px, the suns at its ends.
inline ScenarioSpec SmallDenseTwoSuns(std::uint32_t generations, std::uint32_t snapshot_every) {
  ScenarioSpec spec = SmallTwoSuns(30, generations);
  spec.width = 400;
  spec.height = 300;
  spec.sun_positions = {{350.0, 150.0}, {50.0, 150.0}};
  spec.snapshot_every = snapshot_every;
  return spec;
}

// Small dense swarms where every speed cache is in use (fused sensing, nearby lists, the
// broadcast filter): with the radio beyond sensor reach (no fusion), with capped lists (the
// filter's records of full lists), with asynchronous generations (lists cleared while their
// senders keep their genomes), and one of more than BroadcastFilter::kWholeSwarm robots (the
// filter's shared slots).
struct DenseCase {
  std::uint32_t robots;
  double radio;
  std::uint32_t cap;
  GenerationMode mode;
};
inline constexpr DenseCase kDenseCases[] = {{40, 32.0, 0, GenerationMode::kSynchronous},
                                            {40, 80.0, 0, GenerationMode::kSynchronous},
                                            {40, 32.0, 2, GenerationMode::kSynchronous},
                                            {40, 32.0, 0, GenerationMode::kAsynchronous},
                                            {200, 32.0, 0, GenerationMode::kSynchronous}};

inline ScenarioSpec DenseSpec(const DenseCase& c, std::uint32_t generations) {
  ScenarioSpec spec = SmallTwoSuns(c.robots, generations);
  spec.width = c.robots > 100 ? 600 : 300;
  spec.height = c.robots > 100 ? 400 : 200;
  spec.sun_positions = {{spec.width / 2, spec.height / 2}};
  spec.radio_radius = c.radio;
  spec.max_list_size = c.cap;
  spec.generation_mode = c.mode;
  return spec;
}

// The obstacles map (scenarios/maps/obstacles.toml), inline.
inline std::vector<ObstacleSegment> ObstacleMap() {
  const double c[14][4] = {{54, 48, 84, 93},     {19, 326, 84, 298},   {101, 122, 132, 169},
                           {189, 251, 221, 239}, {258, 36, 271, 54},   {294, 86, 349, 162},
                           {216, 436, 351, 363}, {406, 335, 466, 301}, {486, 142, 603, 333},
                           {549, 477, 583, 458}, {634, 428, 686, 398}, {729, 296, 874, 463},
                           {885, 251, 953, 327}, {754, 183, 887, 78}};
  std::vector<ObstacleSegment> out;
  for (const auto& s : c) out.push_back({{s[0], s[1]}, {s[2], s[3]}, 11.0});
  return out;
}

// A (1+1) scenario in code, as the parser makes it from scenarios/one_plus_one_*.toml: a few
// robots in the obstacles map, short evaluations, the evaluation as the period, no radio.
inline ScenarioSpec SmallOnePlusOne(AlgorithmKind kind, std::uint32_t evaluations,
                                    std::uint32_t snapshot_every = 0) {
  ScenarioSpec spec;
  spec.name = "test_one_plus_one";
  spec.algorithm = kind;
  spec.robot_count = 4;
  spec.obstacles = ObstacleMap();
  spec.hidden = 0;
  spec.inputs = {InputGroup::kProximity};
  spec.one_plus_one.evaluation_steps = 40;
  spec.one_plus_one.recovery_steps = 5;
  spec.one_plus_one.max_reevaluations = 2;
  spec.lifetime = spec.one_plus_one.evaluation_steps;
  spec.radio_radius = 0.0;
  spec.generations = evaluations;
  spec.snapshot_every = snapshot_every;
  return spec;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Loads scenarios/NAME.toml from the source tree, with overrides.
inline Result<ScenarioSpec> ShippedScenario(const std::string& name,
                                            const std::vector<std::string>& overrides = {}) {
  const std::string dir = std::string(MEDEA_SOURCE_DIR) + "/scenarios/";
  const std::string text = ReadFile(dir + name + ".toml");
  ScenarioSource source;
  source.text = text;
  source.name = name;
  source.overrides = overrides;
  source.load_file = [dir](const std::string& path) -> Result<std::string> {
    return ReadFile(dir + path);
  };
  return ParseScenario(source);
}

}  // namespace medea::testing
