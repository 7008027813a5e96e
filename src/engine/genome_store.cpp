#include "engine/genome_store.h"

#include <algorithm>

#include "common/check.h"

namespace medea {

void GenomeStore::Configure(std::uint32_t weight_count) {
  MEDEA_CHECK(weight_count > 0);
  weight_count_ = weight_count;
  weights_.clear();
  references_.clear();
  free_.clear();
}

GenomeSlot GenomeStore::Add(std::span<const double> weights) {
  MEDEA_CHECK(weights.size() == weight_count_);
  GenomeSlot slot;
  if (free_.empty()) {
    MEDEA_CHECK(references_.size() < kNoSlot);
    slot = static_cast<GenomeSlot>(references_.size());
    references_.push_back(0);
    weights_.resize(weights_.size() + weight_count_);
  } else {
    slot = free_.back();
    free_.pop_back();
  }
  references_[slot] = 1;
  std::copy(weights.begin(), weights.end(), weights_.begin() + std::size_t{slot} * weight_count_);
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
  return weights_.capacity() * sizeof(double) + references_.capacity() * sizeof(std::uint32_t) +
         free_.capacity() * sizeof(GenomeSlot);
}

}  // namespace medea
