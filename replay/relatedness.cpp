#include "replay/relatedness.h"

#include <fmt/format.h>

#include <cmath>

#include "common/check.h"
#include "common/ids.h"

namespace medea {

double EuclideanDistance(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

RelatednessTracker::RelatednessTracker(Time lifetime, std::uint64_t seed, std::uint32_t pairs)
    : lifetime_(lifetime), seed_(seed), pairs_(pairs) {
  MEDEA_CHECK(lifetime > 0);
}

RelatednessRow& RelatednessTracker::RowFor(std::int64_t generation) {
  while (static_cast<std::int64_t>(rows_.size()) <= generation) {
    const auto g = static_cast<std::int64_t>(rows_.size());
    rows_.push_back(RelatednessRow{g, g * lifetime_});
    in_range_sum_.push_back(0.0);
  }
  return rows_[static_cast<std::size_t>(generation)];
}

void RelatednessTracker::SampleBoundary(std::int64_t generation) {
  RelatednessRow& row = RowFor(generation);
  row.living = static_cast<std::int64_t>(living_.size());
  if (living_.size() < 2 || pairs_ == 0) return;
  scratch_.clear();
  for (const auto& [id, weights] : living_) scratch_.push_back(&weights);
  RandomStream rng(seed_, kRelatednessPurpose, static_cast<std::uint32_t>(generation));
  const std::uint64_t n = scratch_.size();
  double sum = 0.0;
  for (std::uint32_t k = 0; k < pairs_; ++k) {
    const std::uint64_t i = rng.Below(n);
    std::uint64_t j = rng.Below(n - 1);
    if (j >= i) ++j;  // a distinct second genome
    sum += EuclideanDistance(*scratch_[i], *scratch_[j]);
  }
  row.random_pairs = pairs_;
  row.random_mean = sum / pairs_;
}

void RelatednessTracker::SampleBoundariesBefore(Time time) {
  while (next_boundary_ * lifetime_ < time) SampleBoundary(next_boundary_++);
}

void RelatednessTracker::End(std::uint64_t genome, std::uint32_t robot) {
  if (genome == kNoGenome) return;
  living_.erase(genome);
  if (robot < robot_genome_.size() && robot_genome_[robot] == genome) robot_genome_[robot] = kNoGenome;
}

void RelatednessTracker::Record(const Event& event) {
  const Time time = EventTime(event);
  // Everything at or before g L has been seen once an event after it arrives.
  SampleBoundariesBefore(time);
  last_time_ = std::max(last_time_, time);
  if (const auto* b = std::get_if<BirthEvent>(&event)) {
    living_[b->genome] = b->weights;
    if (robot_genome_.size() <= b->robot) robot_genome_.resize(b->robot + 1, kNoGenome);
    robot_genome_[b->robot] = b->genome;
  } else if (const auto* s = std::get_if<SelectionEvent>(&event)) {
    End(s->ended_genome, s->robot);
  } else if (const auto* i = std::get_if<InactiveEvent>(&event)) {
    End(i->ended_genome, i->robot);
  } else if (const auto* d = std::get_if<DeathEvent>(&event)) {
    End(d->genome, d->robot);
  } else if (const auto* r = std::get_if<ReceptionEvent>(&event)) {
    if (r->receiver >= robot_genome_.size() || robot_genome_[r->receiver] == kNoGenome) return;
    const auto sender = living_.find(r->genome);
    const auto receiver = living_.find(robot_genome_[r->receiver]);
    if (sender == living_.end() || receiver == living_.end()) return;
    const std::int64_t generation = time > 0 ? (time - 1) / lifetime_ : 0;
    RelatednessRow& row = RowFor(generation);
    ++row.receptions;
    in_range_sum_[static_cast<std::size_t>(generation)] +=
        EuclideanDistance(sender->second, receiver->second);
  }
}

std::vector<RelatednessRow> RelatednessTracker::Finish() {
  // The last boundary at or before the last event is sampled too.
  SampleBoundariesBefore(last_time_ + 1);
  for (std::size_t g = 0; g < rows_.size(); ++g) {
    if (rows_[g].receptions > 0) rows_[g].in_range_mean = in_range_sum_[g] / rows_[g].receptions;
  }
  return std::move(rows_);
}

std::string RelatednessTracker::CsvHeader() {
  return "generation,time,receptions,in_range_distance,living,random_pairs,random_distance";
}

std::string RelatednessTracker::CsvRow(const RelatednessRow& row) {
  return fmt::format("{},{},{},{},{},{},{}", row.generation, row.time, row.receptions,
                     row.receptions > 0 ? fmt::format("{:.6f}", row.in_range_mean) : "",
                     row.living, row.random_pairs,
                     row.random_pairs > 0 ? fmt::format("{:.6f}", row.random_mean) : "");
}

}  // namespace medea
