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
  // The entries of a genome a robot still carries refer to the robot's slot, as in the run.
  for (RobotId r = 0; r < robots_.count; ++r) {
    if (robots_.genome[r] == kNoGenome) continue;
    if (!slot_of_.emplace(robots_.genome[r], robots_.weights_slot[r]).second) continue;
    robots_.genomes->Retain(robots_.weights_slot[r]);
    held_.push_back(robots_.weights_slot[r]);
  }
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
  for (GenomeSlot slot : held_) robots_.genomes->Release(slot);
}

}  // namespace medea
