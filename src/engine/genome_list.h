// GenomeList: the genomes a robot received during its current generation (docs/model.md,
// "Genome list").
//
// Keyed by genome id: the first reception of an id is kept, later ones change nothing. With a
// cap, a full list refuses new ids (first-met-first-served). Entries keep their arrival order,
// which is deterministic because receptions happen in event order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"

namespace medea {

struct GenomeCopy {
  GenomeId id = kNoGenome;
  RobotId sender = 0;
  double sigma = 0.0;
  std::uint32_t depth = 0;
};

class GenomeList {
 public:
  // REQUIRES: weight_count > 0. max_size 0 means unbounded.
  void Configure(std::uint32_t weight_count, std::uint32_t max_size);

  bool Contains(GenomeId id) const;
  bool Full() const { return max_size_ != 0 && entries_.size() >= max_size_; }

  // Stores a copy unless its id is already here or the list is full. Returns true if stored.
  bool Offer(const GenomeCopy& copy, std::span<const double> weights);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const GenomeCopy& entry(std::size_t i) const { return entries_[i]; }
  std::span<const double> weights(std::size_t i) const {
    return {weights_.data() + i * weight_count_, weight_count_};
  }
  void Clear();

 private:
  std::uint32_t weight_count_ = 0;
  std::uint32_t max_size_ = 0;
  std::vector<GenomeId> ids_;  // parallel to entries_, scanned by Contains
  std::vector<GenomeCopy> entries_;
  std::vector<double> weights_;
};

}  // namespace medea
