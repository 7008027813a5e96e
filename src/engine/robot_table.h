// RobotTable: the mutable state of every robot, as struct-of-arrays columns indexed by RobotId,
// so that a pass over one field of every robot reads one contiguous array.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/ids.h"
#include "common/time.h"
#include "engine/genome_list.h"
#include "engine/genome_store.h"
#include "geometry/vec2.h"
#include "numeric/random_stream.h"

namespace medea {

struct RobotTable {
  void Resize(std::uint32_t robot_count, std::uint32_t weight_count, std::uint32_t outputs,
              std::uint32_t max_list_size);

  std::uint32_t count = 0;
  std::uint32_t weight_count = 0;
  std::uint32_t output_count = 0;

  // Body.
  std::vector<Vec2> position;
  std::vector<double> heading;  // radians in [-pi, pi)
  // dm::Cos and dm::Sin of heading, kept with it: motion computes them, sensing reuses them.
  std::vector<double> heading_cos;
  std::vector<double> heading_sin;

  // Genome of the current generation (valid while active).
  std::vector<std::uint8_t> active;
  std::vector<GenomeId> genome;
  std::vector<double> sigma;
  std::vector<std::uint32_t> depth;
  std::vector<double> weights;  // count x weight_count

  // The last genome the robot carried while active, for kin tournament selection.
  std::vector<std::uint8_t> has_previous;
  std::vector<double> previous_weights;  // count x weight_count

  std::vector<std::uint32_t> inactive_generations;  // consecutive generations spent inactive

  // The weights the lists refer to. Behind a pointer so that the lists' pointer to it survives
  // moving the table.
  std::unique_ptr<GenomeStore> genomes = std::make_unique<GenomeStore>();
  std::vector<GenomeList> lists;
  // Not state: the store's copy of each robot's current genome, made when it first sends it
  // (shared_slot, holding one reference; kNoSlot before), and that genome's id.
  std::vector<GenomeSlot> shared_slot;
  std::vector<GenomeId> shared_genome;

  // Energy (docs/model.md, "Food and energy").
  std::vector<double> energy;
  std::vector<std::uint8_t> deaf;           // dead and not yet listening (DeathRule::kDeafThenListen)
  std::vector<std::uint8_t> needs_revival;  // lost its genome to exhaustion; refilled on revival
  // Active steps a revived robot has still to take before it broadcasts (energy.maturity_steps).
  std::vector<std::uint32_t> silent_steps;

  // The lifetime under way.
  std::vector<std::uint32_t> active_steps;
  std::vector<double> harvested;
  std::vector<double> consumed;

  // Clock.
  std::vector<Time> period;            // time units per control step
  std::vector<std::uint64_t> steps;    // control steps taken since time 0
  std::vector<std::uint32_t> sequence; // per-entity event sequence counter
  // Generation epoch: a death restarts the robot's clock, and GenerationEnd events scheduled
  // under an older epoch are ignored when they come up.
  std::vector<std::uint32_t> epoch;

  // Controller outputs of the current step (count x output_count).
  std::vector<double> outputs;

  // Per-robot random streams.
  std::vector<RandomStream> genome_rng;
  std::vector<RandomStream> selection_rng;
  std::vector<RandomStream> mutation_rng;

  void SetHeading(RobotId r, double h);

  std::span<double> Weights(RobotId r) {
    return {weights.data() + std::size_t{r} * weight_count, weight_count};
  }
  std::span<const double> Weights(RobotId r) const {
    return {weights.data() + std::size_t{r} * weight_count, weight_count};
  }
  std::span<double> PreviousWeights(RobotId r) {
    return {previous_weights.data() + std::size_t{r} * weight_count, weight_count};
  }

  // The store's slot for r's current genome, copying its weights there the first time.
  // REQUIRES: r carries a genome.
  GenomeSlot ShareGenome(RobotId r);
  // r's genome changes (or goes): the store may free the copy once no list refers to it.
  void ForgetSharedGenome(RobotId r);
};

}  // namespace medea
