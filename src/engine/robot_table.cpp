#include "engine/robot_table.h"

#include <algorithm>

#include "common/check.h"
#include "numeric/det_math.h"

namespace medea {

void RobotTable::Resize(std::uint32_t robot_count, std::uint32_t weights_per_robot,
                        std::uint32_t outputs_per_robot, std::uint32_t max_list_size) {
  count = robot_count;
  weight_count = weights_per_robot;
  output_count = outputs_per_robot;
  order.Reset(count);
  position.assign(count, Vec2{});
  heading.assign(count, 0.0);
  heading_cos.assign(count, 1.0);
  heading_sin.assign(count, 0.0);
  active.assign(count, 0);
  genome.assign(count, kNoGenome);
  sigma.assign(count, 0.0);
  depth.assign(count, 0);
  has_previous.assign(count, 0);
  inactive_generations.assign(count, 0);
  lists.clear();
  lists.resize(count);
  genomes->Configure(weight_count);
  for (GenomeList& list : lists) list.Configure(genomes.get(), max_list_size);
  // Every robot starts with zero weights, current and previous, all in one slot.
  const GenomeSlot zeros = genomes->AddBlank();
  const std::span<double> blank = genomes->Fill(zeros);
  std::fill(blank.begin(), blank.end(), 0.0);
  weights_slot.assign(count, zeros);
  previous_slot.assign(count, zeros);
  for (std::uint32_t i = 0; i < 2 * count; ++i) genomes->Retain(zeros);
  genomes->Release(zeros);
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
  genome_draws.assign(count, 0);
  selection_draws.assign(count, 0);
  mutation_draws.assign(count, 0);
}

std::span<double> RobotTable::NewWeights(RobotId r) {
  genomes->Release(weights_slot[r]);
  weights_slot[r] = genomes->AddBlank();
  return genomes->Fill(weights_slot[r]);
}

void RobotTable::SetWeights(RobotId r, std::span<const double> w) {
  MEDEA_CHECK(w.size() == weight_count);
  const std::span<double> out = NewWeights(r);
  std::copy(w.begin(), w.end(), out.begin());
}

void RobotTable::RememberAsPrevious(RobotId r) {
  genomes->Retain(weights_slot[r]);
  genomes->Release(previous_slot[r]);
  previous_slot[r] = weights_slot[r];
  has_previous[r] = 1;
}

RobotStream RobotTable::Stream(RandomPurpose purpose, RobotId r) {
  std::vector<std::uint64_t>* draws = nullptr;
  if (purpose == RandomPurpose::kInitialGenome) draws = &genome_draws;
  if (purpose == RandomPurpose::kSelection) draws = &selection_draws;
  if (purpose == RandomPurpose::kMutation) draws = &mutation_draws;
  MEDEA_CHECK(draws != nullptr);
  return RobotStream(stream_seed, purpose, IdOf(r), (*draws)[r]);
}

void RobotTable::Reorder(std::span<const std::uint32_t> from, const RowPermutation& rows) {
  order.Reorder(from);
  rows.Apply(&position);
  rows.Apply(&heading);
  rows.Apply(&heading_cos);
  rows.Apply(&heading_sin);
  rows.Apply(&active);
  rows.Apply(&genome);
  rows.Apply(&sigma);
  rows.Apply(&depth);
  rows.Apply(&weights_slot);
  rows.Apply(&has_previous);
  rows.Apply(&previous_slot);
  rows.Apply(&inactive_generations);
  rows.Apply(&lists);
  rows.Apply(&energy);
  rows.Apply(&deaf);
  rows.Apply(&needs_revival);
  rows.Apply(&silent_steps);
  rows.Apply(&active_steps);
  rows.Apply(&harvested);
  rows.Apply(&consumed);
  rows.Apply(&steps);
  rows.Apply(&outputs, output_count);
  rows.Apply(&genome_draws);
  rows.Apply(&selection_draws);
  rows.Apply(&mutation_draws);
  const std::vector<GenomeSlot> new_of = genomes->Renumber(weights_slot);
  for (GenomeSlot& s : weights_slot) s = new_of[s];
  for (GenomeSlot& s : previous_slot) s = new_of[s];
  for (GenomeList& list : lists) list.RenumberSlots(new_of);
}

void RobotTable::SetHeading(RobotId r, double h) {
  heading[r] = h;
  dm::SinCos(h, &heading_sin[r], &heading_cos[r]);
}

}  // namespace medea
