#include "engine/one_plus_one_table.h"

namespace medea {

void OnePlusOneTable::Resize(std::uint32_t robot_count, std::uint32_t weights) {
  count = robot_count;
  weight_count = weights;
  champion.assign(robot_count, kNoGenome);
  champion_depth.assign(robot_count, 0);
  champion_fitness.assign(robot_count, 0.0);
  champion_weights.assign(std::size_t{robot_count} * weights, 0.0);
  reevaluations.assign(robot_count, 0);
  evaluating_champion.assign(robot_count, 0);
  fitness.assign(robot_count, 0.0);
  choice_rng.assign(robot_count, RandomStream());
  mutation_rng.assign(robot_count, RandomStream());
  genome_rng.assign(robot_count, RandomStream());
}

void OnePlusOneTable::Reorder(const RowPermutation& rows) {
  rows.Apply(&champion);
  rows.Apply(&champion_depth);
  rows.Apply(&champion_fitness);
  rows.Apply(&champion_weights, weight_count);
  rows.Apply(&reevaluations);
  rows.Apply(&evaluating_champion);
  rows.Apply(&fitness);
  rows.Apply(&choice_rng);
  rows.Apply(&mutation_rng);
  rows.Apply(&genome_rng);
}

}  // namespace medea
