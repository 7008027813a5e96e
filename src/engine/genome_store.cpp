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

std::vector<GenomeSlot> GenomeStore::Renumber(std::span<const GenomeSlot> first) {
  const auto count = static_cast<GenomeSlot>(references_.size());
  std::vector<GenomeSlot> new_of(count, kNoSlot);
  std::vector<GenomeSlot> from;  // from[t]: the old slot that becomes slot t
  from.reserve(count);
  const auto take = [&](GenomeSlot old) {
    if (new_of[old] != kNoSlot) return;
    new_of[old] = static_cast<GenomeSlot>(from.size());
    from.push_back(old);
  };
  for (const GenomeSlot s : first) {
    MEDEA_CHECK(s < count && references_[s] > 0);
    take(s);
  }
  for (GenomeSlot s = 0; s < count; ++s) {
    if (references_[s] > 0) take(s);
  }
  const auto live = static_cast<GenomeSlot>(from.size());
  for (GenomeSlot s = 0; s < count; ++s) take(s);  // the free slots
  // Apply the permutation cycle by cycle, through one slot's worth of room.
  std::vector<double> held(weight_count_);
  std::vector<std::uint8_t> done(count, 0);
  for (GenomeSlot start = 0; start < count; ++start) {
    if (done[start] || from[start] == start) continue;
    std::copy_n(At(start), weight_count_, held.data());
    const std::uint32_t held_references = references_[start];
    GenomeSlot t = start;
    while (from[t] != start) {
      std::copy_n(At(from[t]), weight_count_, At(t));
      references_[t] = references_[from[t]];
      done[t] = 1;
      t = from[t];
    }
    std::copy_n(held.data(), weight_count_, At(t));
    references_[t] = held_references;
    done[t] = 1;
  }
  // The lowest free slot is reused first, so that new genomes fill the store from the front.
  free_.clear();
  for (GenomeSlot s = count; s > live; --s) free_.push_back(s - 1);
  return new_of;
}

std::size_t GenomeStore::bytes() const {
  return blocks_.size() * std::size_t{kBlockSlots} * weight_count_ * sizeof(double) +
         blocks_.capacity() * sizeof(blocks_[0]) + references_.capacity() * sizeof(std::uint32_t) +
         free_.capacity() * sizeof(GenomeSlot);
}

}  // namespace medea
