#include "engine/list_restore.h"

#include <algorithm>
#include <cstring>

namespace medea {
namespace {

// Bit for bit, so that a NaN weight matches itself.
bool SameBits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

ListRestore::ListRestore(RobotTable& robots) : robots_(robots) {
  for (RobotId r = 0; r < robots_.count; ++r) robots_.ForgetSharedGenome(r);
}

bool ListRestore::Add(GenomeList& list, const GenomeCopy& copy, std::span<const double> weights) {
  if (copy.id == kNoGenome) return false;
  GenomeStore& store = *robots_.genomes;
  GenomeSlot slot;
  if (const auto found = slot_of_.find(copy.id); found != slot_of_.end()) {
    slot = found->second;
    if (!SameBits(store.Weights(slot), weights)) return false;
  } else {
    slot = store.Add(weights);
    slot_of_.emplace(copy.id, slot);
    held_.push_back(slot);
  }
  return list.Offer(copy, slot);
}

ListRestore::~ListRestore() {
  GenomeStore& store = *robots_.genomes;
  for (RobotId r = 0; r < robots_.count; ++r) {
    const auto found = slot_of_.find(robots_.genome[r]);
    if (found == slot_of_.end() || !SameBits(store.Weights(found->second), robots_.Weights(r))) {
      continue;
    }
    store.Retain(found->second);
    robots_.shared_slot[r] = found->second;
    robots_.shared_genome[r] = robots_.genome[r];
  }
  for (GenomeSlot slot : held_) store.Release(slot);
}

}  // namespace medea
