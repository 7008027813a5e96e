// RobotTable: the mutable state of every robot, as struct-of-arrays columns, so that a pass over
// one field of every robot reads one contiguous array. A column's row r holds robot
// order.id_of(r) (engine/storage_order.h): the engine passes rows, and names robots by id only
// where the model sees them (events, random streams, the queue).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/ids.h"
#include "common/time.h"
#include "engine/genome_list.h"
#include "engine/genome_store.h"
#include "engine/robot_stream.h"
#include "engine/storage_order.h"
#include "geometry/vec2.h"
#include "numeric/random_stream.h"

namespace medea {

struct RobotTable {
  void Resize(std::uint32_t robot_count, std::uint32_t weight_count, std::uint32_t outputs,
              std::uint32_t max_list_size);

  std::uint32_t count = 0;
  std::uint32_t weight_count = 0;
  std::uint32_t output_count = 0;
  StorageOrder order;  // not state: which robot each row holds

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

  // Every robot's weights live in the genome store: its current ones (still there once it goes
  // inactive, zeros before its first genome) and the last genome it carried while active, for
  // kin tournament selection (zeros until then). Each slot holds one reference of the robot's;
  // a genome's weights never change once born, so lists that receive it share the same slot.
  std::unique_ptr<GenomeStore> genomes = std::make_unique<GenomeStore>();
  std::vector<GenomeSlot> weights_slot;
  std::vector<std::uint8_t> has_previous;
  std::vector<GenomeSlot> previous_slot;

  std::vector<std::uint32_t> inactive_generations;  // consecutive generations spent inactive

  // Each list points at the store, which sits behind a pointer so that moving the table keeps it.
  std::vector<GenomeList> lists;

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

  // Clock. period, sequence and epoch are indexed by robot id, not by row: they are read where
  // the id is at hand (the queue's events, in id order), so they need no reordering. steps is
  // indexed by row, as the columns above.
  std::vector<Time> period;            // time units per control step
  std::vector<std::uint64_t> steps;    // control steps taken since time 0
  std::vector<std::uint32_t> sequence; // per-entity event sequence counter
  // Generation epoch: a death restarts the robot's clock, and GenerationEnd events scheduled
  // under an older epoch are ignored when they come up.
  std::vector<std::uint32_t> epoch;

  // Controller outputs of the current step (count x output_count).
  std::vector<double> outputs;

  // Per-robot random streams, held as their counters alone: a stream's draws are a pure function
  // of (seed, purpose, robot, counter), so Stream rebuilds the rest when it is needed.
  std::uint64_t stream_seed = 0;
  std::vector<std::uint64_t> genome_draws;     // RandomPurpose::kInitialGenome
  std::vector<std::uint64_t> selection_draws;  // RandomPurpose::kSelection
  std::vector<std::uint64_t> mutation_draws;   // RandomPurpose::kMutation

  RobotId IdOf(std::uint32_t row) const { return order.id_of(row); }
  // Every column indexed by row moves its rows alike (StorageOrder::Reorder), and the genome
  // store then puts the robots' current weights in row order (GenomeStore::Renumber).
  void Reorder(std::span<const std::uint32_t> from, const RowPermutation& rows);

  void SetHeading(RobotId r, double h);

  std::span<const double> Weights(RobotId r) const { return genomes->Weights(weights_slot[r]); }
  std::span<const double> PreviousWeights(RobotId r) const {
    return genomes->Weights(previous_slot[r]);
  }
  // r takes new weights: a fresh slot, to be filled through the span before anything reads it.
  std::span<double> NewWeights(RobotId r);
  // Copies other weights in as r's, as NewWeights does.
  void SetWeights(RobotId r, std::span<const double> weights);
  // r's current weights become its previous genome's (has_previous set).
  void RememberAsPrevious(RobotId r);
  // The stream for purpose (kInitialGenome, kSelection or kMutation) of the robot at row r.
  RobotStream Stream(RandomPurpose purpose, RobotId r);

  // The store's slot for r's current weights, for a list entry to refer to.
  GenomeSlot ShareGenome(RobotId r) const { return weights_slot[r]; }
};

}  // namespace medea
