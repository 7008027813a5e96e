// ScenarioSpec: the plain, parsed form of a scenario file, with documented defaults
// (the first of three forms: spec -> compiled world (engine/world.h) -> running state
// (engine/simulation.h)).
//
// Nothing here is validated beyond what the parser checks; invariants of the compiled world live
// in engine/world.h. Defaults are those shared by every scenario of the original study
// (docs/model.md, "Scenarios").
// The canonical text of a spec (scenario_text.h) lists every field, so a log header rebuilds the
// exact run without the original file or its map.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "scenario/reality_gap_spec.h"

namespace medea {

// An obstacle: a segment with a thickness (a capsule of half-width thickness / 2).
struct ObstacleSegment {
  Vec2 a;
  Vec2 b;
  double thickness = 10.0;
  bool operator==(const ObstacleSegment&) const = default;
};

enum class GenerationMode { kSynchronous, kAsynchronous };

// The adaptation algorithm every robot runs (docs/model.md, "Adaptation algorithms").
enum class AlgorithmKind {
  kMedea,                   // mEDEA: genomes spread by radio, no fitness
  kOnePlusOneOnline,        // (1+1)-ONLINE: each robot alone, a champion and its challengers
  kOnePlusOneRestartOnline, // (1+1)-RESTART-ONLINE: the same, restarting when re-evaluations run out
};

// [one_plus_one]: the parameters of both (1+1) algorithms, with the values of the author's own
// (1+1)-ONLINE code.
struct OnePlusOneSpec {
  std::uint32_t evaluation_steps = 150;  // steps of one evaluation, recovery included
  std::uint32_t recovery_steps = 15;     // its first steps, run but not counted in the fitness
  double p_reevaluate = 0.2;             // chance that an evaluation re-runs the champion
  std::uint32_t max_reevaluations = 10;  // RESTART-ONLINE: re-evaluations before a restart
  double sigma_initial = 1.0;  // initial weights are N(0, sigma_initial); the first sigma
  double sigma_min = 0.0001;   // sigma after a new champion or a restart
  double sigma_max = 4.0;      // sigma doubles after each failed challenger, up to this
  double weight_bound = 4.0;   // weights are clamped to [-weight_bound, weight_bound]
  bool operator==(const OnePlusOneSpec&) const = default;
};
enum class SelectionMethod { kRandom, kKinTournament };

// Controller input groups, in the order they appear in the input vector.
enum class InputGroup {
  kProximity,  // 8 values: distance / range in [0, 1]
  kSun,        // 2 values: bearing / pi in [-1, 1], distance / arena diagonal in [0, 1]
  kFood,       // 2 values: nearest available item's bearing / pi, distance / sensor range
               //   clamped to 1 (no item in range: 0 and 1)
  kEnergy,     // 1 value: energy / maximum (1 during a free run)
};

// How long a harvested food item stays away (docs/model.md, "Food").
enum class RegrowRule {
  kFixedDelay,       // food.regrow_delay steps
  kActiveRobots,     // regrow_delay if n < regrow_threshold, else regrow_slope * n + regrow_offset
                     //   steps, n = active robots at harvest time (free_run_then_energy)
  kHarvestFraction,  // amount / food.value * food.lag_max steps (commons' EP_Lag)
};

// How much a robot takes from an item it touches.
enum class HarvestMode {
  kWhole,      // the whole item (food.value); what exceeds the room left is lost
  kFraction,   // h * food.value, h = (tanh(out_2) + 1) / 2 from a third controller output
  kFixedCost,  // max(0, min(food.value, room left) - energy.fixed_cost); third output unused
};

// What happens to a robot whose energy reaches zero (its genome is lost in both).
enum class DeathRule {
  kWaitForGenome,   // stands still, listening, until its generation ends; then refilled to
                    //   energy.revival and selects as usual (free_run_then_energy)
  kDeafThenListen,  // its clock restarts: one generation still and deaf, then still and
                    //   listening until a generation ends with a genome received; refilled on
                    //   revival (commons)
};

// When a robot that died gets its revival level (docs/model.md, "Deaths and revivals").
enum class RefillRule {
  kOnRevival,  // when it revives (free_run_then_energy)
  kAtDeath,    // at once, at its death; it keeps the level, unspent, until it revives (commons)
};

struct ScenarioSpec {
  std::string name = "unnamed";

  // [world]
  double width = 1024.0;
  double height = 530.0;
  std::vector<ObstacleSegment> obstacles;  // [[world.obstacle]] plus those of world.map

  // [robots]
  std::uint32_t robot_count = 100;
  double robot_radius = 2.5;
  double sensor_range = 64.0;
  double v_max = 2.0;        // px per step
  double w_max_deg = 30.0;   // degrees per step

  // [controller]
  std::uint32_t hidden = 5;  // 0: perceptron, no hidden layer
  std::vector<InputGroup> inputs = {InputGroup::kProximity, InputGroup::kSun};

  // [algorithm]
  AlgorithmKind algorithm = AlgorithmKind::kMedea;
  // [one_plus_one] (the (1+1) algorithms only)
  OnePlusOneSpec one_plus_one;

  // [medea] (mEDEA only; a (1+1) run has lifetime = one_plus_one.evaluation_steps and no radio)
  std::uint32_t lifetime = 400;  // steps per generation
  double radio_radius = 32.0;    // centre-to-centre communication radius, px
  double sigma_initial = 0.1;
  double sigma_min = 0.01;
  double sigma_max = 0.5;
  double alpha = 0.35;
  SelectionMethod selection = SelectionMethod::kRandom;
  std::uint32_t tournament_size = 3;
  std::uint32_t max_list_size = 0;  // 0: unbounded
  bool weight_bounds = true;        // keep weights in [-1, 1] by reflection
  std::uint32_t restart_after_inactive_generations = 0;  // 0: never restart

  // [clock]
  GenerationMode generation_mode = GenerationMode::kSynchronous;
  // Asynchronous only: each robot's step period is kStep * (1 + u * period_drift), u uniform in
  // [-1, 1], rounded to whole time units. 0 keeps every robot on the common step grid.
  double period_drift = 0.0;
  // The physical duration of one step, in seconds (e-puck: 0.2, five control updates a second),
  // so that outputs can show minutes. 0: steps have no physical duration. The model never reads
  // it.
  double seconds_per_step = 0.0;

  // [sun]
  std::vector<Vec2> sun_positions;             // empty: no sun
  std::uint32_t sun_switch_every_generations = 0;  // 0: the sun never moves

  // [food]
  std::uint32_t food_count = 0;      // 0: no food
  double food_radius = 5.0;          // a robot whose centre comes this close harvests the item
  double food_value = 100.0;         // energy an item holds
  RegrowRule regrow = RegrowRule::kFixedDelay;
  std::uint32_t regrow_delay = 400;  // steps
  std::uint32_t regrow_threshold = 50;
  double regrow_slope = 72.0;
  double regrow_offset = -3200.0;
  std::uint32_t lag_max = 400;       // EP_LagMax, steps

  // [energy]
  bool energy_enabled = false;
  // Generations before this one are a free run: no food, no consumption, energy input 1. At its
  // start the food appears and every robot's energy is set to energy_initial. 0: no free run.
  std::uint32_t energy_from_generation = 0;
  double energy_max = 400.0;
  double energy_initial = 400.0;
  double energy_per_step = 1.0;      // consumed per step while active
  double energy_revival = 500.0;     // level after a revival
  HarvestMode harvest = HarvestMode::kWhole;
  double fixed_cost = 0.0;           // kFixedCost only
  DeathRule death = DeathRule::kWaitForGenome;
  RefillRule refill = RefillRule::kOnRevival;
  // A robot that revives does not broadcast during its first energy_maturity_steps active steps
  // (counted across its generation ends). 0: off.
  std::uint32_t energy_maturity_steps = 0;

  // [pressure] Increasing pressure (commons): from step pressure_start_step, food.lag_max grows
  // by pressure_increment every pressure_every steps. pressure_start_step 0: off.
  std::uint64_t pressure_start_step = 0;
  std::uint32_t pressure_every = 4000;
  std::uint32_t pressure_increment = 80;

  // [reality_gap] (e-puck experiment only)
  RealityGapSpec gap;

  // [run]
  std::uint32_t generations = 150;
  std::uint32_t checkpoint_every = 0;  // steps between state digests; 0: one lifetime
  // Generations between the log's snapshots of the model state (at the first checkpoint at or
  // after each multiple); 0: none but the one a stopped run writes.
  std::uint32_t snapshot_every = 50;
  // Ends the run when no robot is active and none can become active again (no restarts).
  bool stop_at_extinction = false;

  bool operator==(const ScenarioSpec&) const = default;
};

}  // namespace medea
