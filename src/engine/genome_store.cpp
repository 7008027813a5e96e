#include "engine/genome_store.h"

#include <algorithm>

#include "common/check.h"

namespace medea {

void GenomeStore::Configure(std::uint32_t weight_count) {
  MEDEA_CHECK(weight_count > 0);
  weight_count_ = weight_count;
  blocks_.clear();
  references_.clear();
  free_.clear();
}

GenomeSlot GenomeStore::Add(std::span<const double> weights) {
  MEDEA_CHECK(weights.size() == weight_count_);
  const GenomeSlot slot = AddBlank();
  std::copy(weights.begin(), weights.end(), At(slot));
  return slot;
}

GenomeSlot GenomeStore::AddBlank() {
  GenomeSlot slot;
  if (free_.empty()) {
    MEDEA_CHECK(references_.size() < kNoSlot);
    slot = static_cast<GenomeSlot>(references_.size());
    references_.push_back(0);
    if (slot % kBlockSlots == 0) {
      const std::size_t doubles = std::size_t{kBlockSlots} * weight_count_;
      blocks_.push_back(std::make_unique_for_overwrite<double[]>(doubles));
    }
  } else {
    slot = free_.back();
    free_.pop_back();
  }
  references_[slot] = 1;
  return slot;
}

void GenomeStore::Retain(GenomeSlot slot) {
  MEDEA_CHECK(slot < references_.size() && references_[slot] > 0);
  ++references_[slot];
}

void GenomeStore::Release(GenomeSlot slot) {
  MEDEA_CHECK(slot < references_.size() && references_[slot] > 0);
  if (--references_[slot] == 0) free_.push_back(slot);
}

std::size_t GenomeStore::bytes() const {
  return blocks_.size() * std::size_t{kBlockSlots} * weight_count_ * sizeof(double) +
         blocks_.capacity() * sizeof(blocks_[0]) + references_.capacity() * sizeof(std::uint32_t) +
         free_.capacity() * sizeof(GenomeSlot);
}

}  // namespace medea
