#include "engine/robot_table.h"

#include "common/check.h"
#include "numeric/det_math.h"

namespace medea {

void RobotTable::Resize(std::uint32_t robot_count, std::uint32_t weights_per_robot,
                        std::uint32_t outputs_per_robot, std::uint32_t max_list_size) {
  count = robot_count;
  weight_count = weights_per_robot;
  output_count = outputs_per_robot;
  position.assign(count, Vec2{});
  heading.assign(count, 0.0);
  heading_cos.assign(count, 1.0);
  heading_sin.assign(count, 0.0);
  active.assign(count, 0);
  genome.assign(count, kNoGenome);
  sigma.assign(count, 0.0);
  depth.assign(count, 0);
  weights.assign(std::size_t{count} * weight_count, 0.0);
  has_previous.assign(count, 0);
  previous_weights.assign(std::size_t{count} * weight_count, 0.0);
  inactive_generations.assign(count, 0);
  lists.clear();
  lists.resize(count);
  genomes->Configure(weight_count);
  for (GenomeList& list : lists) list.Configure(genomes.get(), max_list_size);
  shared_slot.assign(count, kNoSlot);
  shared_genome.assign(count, kNoGenome);
  energy.assign(count, 0.0);
  deaf.assign(count, 0);
  needs_revival.assign(count, 0);
  silent_steps.assign(count, 0);
  active_steps.assign(count, 0);
  harvested.assign(count, 0.0);
  consumed.assign(count, 0.0);
  period.assign(count, kStep);
  steps.assign(count, 0);
  sequence.assign(count, 0);
  epoch.assign(count, 0);
  outputs.assign(std::size_t{count} * output_count, 0.0);
  genome_rng.assign(count, RandomStream{});
  selection_rng.assign(count, RandomStream{});
  mutation_rng.assign(count, RandomStream{});
}

GenomeSlot RobotTable::ShareGenome(RobotId r) {
  MEDEA_CHECK(genome[r] != kNoGenome);
  // Keyed by the id, not by a flag cleared at every change: a genome id names one set of
  // weights for good, so a copy made under this id is still right.
  if (shared_genome[r] == genome[r]) return shared_slot[r];
  ForgetSharedGenome(r);
  shared_slot[r] = genomes->Add(Weights(r));
  shared_genome[r] = genome[r];
  return shared_slot[r];
}

void RobotTable::ForgetSharedGenome(RobotId r) {
  if (shared_slot[r] == kNoSlot) return;
  genomes->Release(shared_slot[r]);
  shared_slot[r] = kNoSlot;
  shared_genome[r] = kNoGenome;
}

void RobotTable::SetHeading(RobotId r, double h) {
  heading[r] = h;
  dm::SinCos(h, &heading_sin[r], &heading_cos[r]);
}

}  // namespace medea
