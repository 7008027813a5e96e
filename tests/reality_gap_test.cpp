// The reality gap of two_suns_real (engine/reality_gap.h, docs/model.md, "two_suns_real"), each
// effect checked where it acts: binary readings reach the controller as 0 or 1, 0 only under the
// threshold; dropouts start at the configured rate, more often in contact, and a robot out of
// the network neither sends nor receives; the sun input changes only when a sample arrives, and
// shows the sun as it was sun_delay steps before.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "engine/reality_gap.h"
#include "engine/simulation.h"
#include "events/event.h"
#include "test_scenarios.h"

namespace medea {
namespace {

// two_suns_real on the common step grid (so that every robot steps at each multiple of kStep),
// with overrides.
ScenarioSpec RealSpec(std::vector<std::string> overrides) {
  overrides.push_back("clock.mode=\"synchronous\"");
  overrides.push_back("clock.period_drift=0");
  Result<ScenarioSpec> spec = testing::ShippedScenario("two_suns_real", overrides);
  REQUIRE(spec.ok());
  return *spec;
}

// Every robot gets the same perceptron: weight 1 from input `from` to output `to`, `bias` on the
// other output (so that robots turn or go), nothing else: output `to` is tanh(input).
std::vector<InjectedGenome> Wired(const World& world, std::uint32_t from, std::uint32_t to,
                                  double bias) {
  const ControllerShape& shape = world.controller();
  REQUIRE(shape.hidden == 0);
  InjectedGenome g;
  g.sigma = 0.1;
  g.weights.assign(shape.WeightCount(), 0.0);
  g.weights[to * (shape.inputs + 1) + from] = 1.0;
  g.weights[(1 - to) * (shape.inputs + 1) + shape.inputs] = bias;
  return std::vector<InjectedGenome>(world.spec().robot_count, g);
}

double Tanh(double x) {
  Activate(&x, 1);
  return x;
}

std::unique_ptr<Simulation> Start(const ScenarioSpec& spec, RunOptions options,
                                  EventSink* sink = nullptr) {
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  Result<std::unique_ptr<Simulation>> sim = Simulation::Create(std::move(*world), options, sink);
  REQUIRE(sim.ok());
  return std::move(*sim);
}

// Continuous proximity readings of every robot, from the simulation's current positions.
std::vector<double> Readings(const Simulation& sim) {
  const World& world = sim.world();
  NeighbourSnapshot snapshot;
  snapshot.Configure(world.width(), world.height(), 16.0, sim.robots().count);
  snapshot.Rebuild(sim.robots().position);
  std::vector<double> out(std::size_t{sim.robots().count} * kProximityRays);
  for (RobotId r = 0; r < sim.robots().count; ++r) {
    SenseProximity(world, sim.robots(), snapshot, r, out.data() + r * kProximityRays);
  }
  return out;
}

bool Touching(const Simulation& sim, RobotId r) {
  const double reach = 2 * sim.world().robot_radius() + kContactGap;
  for (RobotId o = 0; o < sim.robots().count; ++o) {
    if (o != r && LengthSquared(sim.robots().position[o] - sim.robots().position[r]) < reach * reach) {
      return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("binary proximity reaches the controller as 0 under the threshold and 1 otherwise") {
  const ScenarioSpec spec = RealSpec({"reality_gap.dropout_per_minute=0"});
  REQUIRE(spec.gap.binary_proximity_below == 1.0);
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  RunOptions options;
  // Ray 0 (ahead) drives the translation; a slow turn, so that robots reach the walls.
  options.initial_genomes = Wired(*world, 0, 0, 0.02);
  std::unique_ptr<Simulation> sim = Start(spec, options);
  const double near = spec.gap.binary_proximity_below / spec.sensor_range;
  std::uint64_t zeros = 0, ones = 0;
  // Within the first lifetime, before any genome changes.
  for (std::int64_t step = 0; step < 390; ++step) {
    const std::vector<double> before = Readings(*sim);
    sim->RunUntil(StepsToTime(step + 1));
    for (RobotId r = 0; r < spec.robot_count; ++r) {
      const double translation = sim->robots().outputs[std::size_t{r} * 2];
      const bool under = before[r * kProximityRays] < near;
      INFO("step " << step << " robot " << r << " reading " << before[r * kProximityRays]);
      CHECK(translation == (under ? Tanh(0.0) : Tanh(1.0)));
      (under ? zeros : ones) += 1;
    }
  }
  CHECK(zeros > 100);  // robots go straight into the walls and stay there
  CHECK(ones > 100);

  double readings[kProximityRays] = {0.0, 0.1, 1.0 / 6 - 1e-12, 1.0 / 6, 0.5, 1.0, 0.9, 0.2};
  BinaryProximity(1.0, 6.0, readings);
  CHECK(std::vector<double>(readings, readings + kProximityRays) ==
        std::vector<double>{0, 0, 0, 1, 1, 1, 1, 1});
}

TEST_CASE("dropouts start at the configured rate, more often in contact, and silence the radio") {
  // A high rate and a crowded arena, so that a short run holds enough dropouts to measure.
  const ScenarioSpec spec = RealSpec({"robots.count=60", "reality_gap.dropout_per_minute=6",
                                      "reality_gap.dropout_contact_factor=5",
                                      "reality_gap.dropout_steps=4", "run.generations=20"});
  const double chance = DropoutChancePerStep(spec);
  REQUIRE(chance == Approx(0.02));
  VectorSink sink;
  RunOptions options;
  options.seed = 3;
  std::unique_ptr<Simulation> sim = Start(spec, options, &sink);
  std::vector<std::uint32_t> left(spec.robot_count, 0);
  double draws[2] = {0, 0}, starts[2] = {0, 0};  // [not touching, touching]
  std::uint64_t out_steps = 0, checked_receptions = 0;
  std::size_t seen_events = 0;
  for (std::int64_t step = 0; step < 6000; ++step) {
    sim->RunUntil(StepsToTime(step + 1));
    const RealityGapState& gap = sim->reality_gap();
    for (RobotId r = 0; r < spec.robot_count; ++r) {
      if (left[r] <= 1) {  // in the network when it drew
        const int touching = Touching(*sim, r) ? 1 : 0;
        draws[touching] += 1;
        starts[touching] += gap.offline_steps[r] == spec.gap.dropout_steps ? 1 : 0;
      } else {
        CHECK(gap.offline_steps[r] == left[r] - 1);  // a dropout runs its course
      }
      out_steps += gap.Offline(r) ? 1 : 0;
      left[r] = gap.offline_steps[r];
    }
    // This step's receptions: neither end was out of the network.
    for (; seen_events < sink.events.size(); ++seen_events) {
      if (const auto* rx = std::get_if<ReceptionEvent>(&sink.events[seen_events])) {
        CHECK_FALSE(gap.Offline(rx->receiver));
        CHECK_FALSE(gap.Offline(rx->sender));
        ++checked_receptions;
      }
    }
  }
  INFO("draws " << draws[0] << " / " << draws[1] << ", starts " << starts[0] << " / " << starts[1]);
  REQUIRE(draws[1] > 2000);
  for (int touching : {0, 1}) {
    const double p = chance * (touching ? spec.gap.dropout_contact_factor : 1.0);
    const double expected = draws[touching] * p;
    CHECK(std::fabs(starts[touching] - expected) < 4 * std::sqrt(expected * (1 - p)));
  }
  // The rate per minute, as the scenario states it: dropouts per robot-minute in the network
  // when not touching.
  const double minutes = draws[0] * spec.seconds_per_step / 60.0;
  CHECK(starts[0] / minutes == Approx(spec.gap.dropout_per_minute).epsilon(0.15));
  CHECK(out_steps > 0);
  CHECK(checked_receptions > 1000);
}

TEST_CASE("the sun input changes only when a sample arrives, and lags by the delay") {
  const ScenarioSpec spec = RealSpec({"reality_gap.dropout_per_minute=0",
                                      "sun.switch_every_generations=1"});
  const std::uint32_t every = spec.gap.sun_update_every;
  const std::uint32_t delay = spec.gap.sun_delay;
  REQUIRE(every == 5);
  REQUIRE(delay == 3);
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  RunOptions options;
  options.seed = 4;
  options.initial_genomes = Wired(*world, 8, 1, 0.3);  // the sun bearing drives the rotation
  std::unique_ptr<Simulation> sim = Start(spec, options);
  // fresh[k]: every robot's fresh sun reading before its step k.
  std::vector<std::vector<double>> fresh;
  std::vector<double> seen_before;
  LandmarkScratch scratch;
  std::vector<RobotId> ids(spec.robot_count);
  for (RobotId r = 0; r < spec.robot_count; ++r) ids[r] = r;
  std::uint64_t arrivals = 0, changes = 0;
  // Across the sun's move at step 400, within the first lifetime's genomes.
  for (std::uint64_t k = 0; k < 440; ++k) {
    // Everything at this time before the steps (the sun's move at step 400 included).
    sim->RunThroughCheckpoint(StepsToTime(static_cast<std::int64_t>(k)));
    std::vector<double> now(2 * spec.robot_count);
    SenseLandmark(sim->world(), sim->robots(), ids.data(), ids.size(),
                  spec.sun_positions[sim->sun_index()], now.data(), 2, &scratch);
    fresh.push_back(now);
    sim->RunUntil(StepsToTime(static_cast<std::int64_t>(k) + 1));
    const std::vector<double>& seen = sim->reality_gap().sun_seen;
    for (RobotId r = 0; r < spec.robot_count; ++r) {
      INFO("step " << k << " robot " << r);
      const std::uint32_t phase = SunSamplePhase(options.seed, r, every);
      const bool arrival = k >= delay && (k - delay + phase) % every == 0;
      const std::uint64_t taken = k == 0 ? 0 : arrival ? k - delay : ~std::uint64_t{0};
      if (taken != ~std::uint64_t{0}) {
        CHECK(seen[2 * r] == fresh[taken][2 * r]);
        CHECK(seen[2 * r + 1] == fresh[taken][2 * r + 1]);
        arrivals += 1;
        changes += k > 0 && seen[2 * r] != seen_before[2 * r];
      } else {
        CHECK(seen[2 * r] == seen_before[2 * r]);
        CHECK(seen[2 * r + 1] == seen_before[2 * r + 1]);
      }
      // What the controller saw at this step: rotation = tanh(sun bearing seen), while robots
      // carry the wired genome.
      if (k < spec.lifetime) CHECK(sim->robots().outputs[2 * r + 1] == Tanh(seen[2 * r]));
    }
    seen_before = seen;
  }
  CHECK(arrivals > 440 / every * spec.robot_count - spec.robot_count);
  CHECK(changes > arrivals / 2);
}

}  // namespace medea
