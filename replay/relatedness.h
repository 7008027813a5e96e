// Genotypic relatedness per generation (docs/genealogy.md; the study ties altruism to relatedness):
// the mean Euclidean distance between the weights of
//  - robots within communication range: for every reception (a first reception of a genome id
//    by a robot in a generation), the sender's genome against the receiver's current genome,
//    when the receiver is active; receptions in (g L, (g + 1) L] count for generation g (a
//    reception at g L comes before the generation end at that time);
//  - random pairs of distinct genomes alive at g L (after the births at g L), `pairs` of them,
//    drawn with replacement from a stream keyed by (seed, kRelatednessPurpose, g): deterministic,
//    and independent of everything else in the log.
//
// An EventSink fed in log order, so it shares the one pass that builds the GenealogyTable. It
// keeps the weights of the living genomes only (at most one per robot), not of every genome.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/time.h"
#include "events/event_sink.h"
#include "numeric/random_stream.h"

namespace medea {

// Analyses draw from their own purpose so they never share a stream with a run.
inline constexpr auto kRelatednessPurpose = RandomPurpose::kRelatedness;

struct RelatednessRow {
  std::int64_t generation = 0;
  Time time = 0;                     // g L
  std::int64_t receptions = 0;       // receptions with an active receiver
  double in_range_mean = 0.0;        // NaN-free: 0 when receptions == 0 (written NA)
  std::int64_t living = 0;           // genomes alive at g L
  std::int64_t random_pairs = 0;     // 0 when fewer than 2 were alive
  double random_mean = 0.0;
};

class RelatednessTracker final : public EventSink {
 public:
  // REQUIRES: lifetime > 0.
  RelatednessTracker(Time lifetime, std::uint64_t seed, std::uint32_t pairs);
  void Record(const Event& event) override;
  // Closes the generations up to the last event's. REQUIRES: called once, after the last event.
  std::vector<RelatednessRow> Finish();

  static std::string CsvHeader();
  static std::string CsvRow(const RelatednessRow& row);

 private:
  RelatednessRow& RowFor(std::int64_t generation);
  void SampleBoundariesBefore(Time time);  // boundaries g L < time
  void SampleBoundary(std::int64_t generation);
  void End(std::uint64_t genome, std::uint32_t robot);

  const Time lifetime_;
  const std::uint64_t seed_;
  const std::uint32_t pairs_;
  std::map<std::uint64_t, std::vector<double>> living_;  // id order: the sampling is deterministic
  std::vector<std::uint64_t> robot_genome_;              // per robot: its genome, or kNoGenome
  std::vector<RelatednessRow> rows_;
  std::vector<double> in_range_sum_;
  std::int64_t next_boundary_ = 0;  // generation whose boundary is sampled next
  Time last_time_ = 0;
  std::vector<const std::vector<double>*> scratch_;
};

double EuclideanDistance(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace medea
