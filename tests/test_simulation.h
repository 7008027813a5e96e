// A simulation of a scenario built in code, created or restored for a test: the steps every
// engine test repeats before it can run or snapshot one.
#pragma once

#include <catch2/catch.hpp>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "scenario/scenario_spec.h"

namespace medea::testing {

inline std::unique_ptr<Simulation> StartSimulation(const ScenarioSpec& spec, std::uint64_t seed,
                                                   EventSink* sink,
                                                   std::uint32_t pose_every = 0) {
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  RunOptions options;
  options.seed = seed;
  options.pose_every = pose_every;
  auto sim = Simulation::Create(std::move(world.value()), options, sink);
  REQUIRE(sim.ok());
  return std::move(sim.value());
}

// The same scenario and seed restored from a state that a simulation saved.
inline std::unique_ptr<Simulation> RestoreSimulation(const ScenarioSpec& spec, std::uint64_t seed,
                                                     EventSink* sink,
                                                     const std::vector<std::uint8_t>& state) {
  Result<World> world = World::Compile(spec);
  REQUIRE(world.ok());
  RunOptions options;
  options.seed = seed;
  auto sim = Simulation::Restore(std::move(world.value()), options, sink, state);
  REQUIRE(sim.ok());
  return std::move(sim.value());
}

}  // namespace medea::testing
