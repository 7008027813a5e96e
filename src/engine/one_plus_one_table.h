// OnePlusOneTable: the (1+1) algorithms' state of every robot (engine/one_plus_one.h), as
// struct-of-arrays columns in the RobotTable's rows. Empty in a mEDEA run. The genome a robot runs
// (the champion again, or a challenger) is the RobotTable's; its sigma column holds the
// algorithm's mutation step.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "engine/storage_order.h"
#include "numeric/random_stream.h"

namespace medea {

struct OnePlusOneTable {
  void Resize(std::uint32_t robot_count, std::uint32_t weight_count);
  // Moves the rows as RobotTable::Reorder does.
  void Reorder(const RowPermutation& rows);

  std::uint32_t count = 0;  // 0 in a mEDEA run
  std::uint32_t weight_count = 0;

  // The champion.
  std::vector<GenomeId> champion;
  std::vector<std::uint32_t> champion_depth;
  std::vector<double> champion_fitness;
  std::vector<double> champion_weights;  // count x weight_count
  std::vector<std::uint32_t> reevaluations;  // of the champion, since it won or the restart

  // The evaluation under way.
  std::vector<std::uint8_t> evaluating_champion;  // 1: a re-evaluation; 0: a challenger
  std::vector<double> fitness;                    // summed over its counted steps so far

  // Per-robot random streams: the re-evaluation coin, the challengers' Gaussian noise, and the
  // random genomes (initial and after restarts).
  std::vector<RandomStream> choice_rng;
  std::vector<RandomStream> mutation_rng;
  std::vector<RandomStream> genome_rng;

  std::span<double> ChampionWeights(RobotId r) {
    return {champion_weights.data() + std::size_t{r} * weight_count, weight_count};
  }
  std::span<const double> ChampionWeights(RobotId r) const {
    return {champion_weights.data() + std::size_t{r} * weight_count, weight_count};
  }
};

}  // namespace medea
