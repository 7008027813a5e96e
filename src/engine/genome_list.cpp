#include "engine/genome_list.h"

#include <algorithm>
#include <bit>

#include "common/check.h"

namespace medea {

void GenomeList::Configure(GenomeStore* store, std::uint32_t max_size) {
  MEDEA_CHECK(store != nullptr);
  store_ = store;
  max_size_ = max_size;
  entries_.clear();
  table_.clear();
}

std::size_t GenomeList::Home(GenomeId id) const {
  // Fibonacci hashing: ids are consecutive integers, and the top bits of the product spread
  // them over the table.
  const int bits = std::countr_zero(table_.size());
  return static_cast<std::size_t>((id * 0x9E3779B97F4A7C15ull) >> (64 - bits));
}

bool GenomeList::Contains(GenomeId id) const {
  if (table_.empty() || id == kNoGenome) return false;  // kNoGenome marks the empty places
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = Home(id);; i = (i + 1) & mask) {
    if (table_[i] == id) return true;
    if (table_[i] == kNoGenome) return false;
  }
}

void GenomeList::Rehash(std::size_t table_size) {
  std::vector<GenomeId>(table_size, kNoGenome).swap(table_);
  const std::size_t mask = table_size - 1;
  for (const Entry& e : entries_) {
    std::size_t i = Home(e.id);
    while (table_[i] != kNoGenome) i = (i + 1) & mask;
    table_[i] = e.id;
  }
}

bool GenomeList::Offer(const GenomeCopy& copy, GenomeSlot slot) {
  if (Full() || copy.id == kNoGenome) return false;
  if (table_.empty() || Crowded(entries_.size() + 1, table_.size())) {
    Rehash(std::max(kMinTable, 2 * table_.size()));
  }
  const std::size_t mask = table_.size() - 1;
  std::size_t i = Home(copy.id);
  for (; table_[i] != kNoGenome; i = (i + 1) & mask) {
    if (table_[i] == copy.id) return false;
  }
  table_[i] = copy.id;
  store_->Retain(slot);
  entries_.push_back(Entry{copy.id, copy.sigma, copy.sender, copy.depth, slot});
  return true;
}

void GenomeList::Clear() {
  for (const Entry& e : entries_) store_->Release(e.slot);
  ShrinkForNextGeneration();
  entries_.clear();
  std::fill(table_.begin(), table_.end(), kNoGenome);
}

void GenomeList::ShrinkForNextGeneration() {
  const std::size_t used = entries_.size();
  if (entries_.capacity() > kMinEntries && 4 * used <= entries_.capacity()) {
    // Fresh storage with room for twice this generation's entries (the old is freed).
    std::vector<Entry> fresh;
    fresh.reserve(2 * used);
    entries_.swap(fresh);
  }
  // The smallest table with room for twice this generation's entries, if smaller.
  std::size_t table = kMinTable;
  while (Crowded(2 * used, table)) table *= 2;
  if (table < table_.size()) std::vector<GenomeId>(table, kNoGenome).swap(table_);
}

void GenomeList::RenumberSlots(std::span<const GenomeSlot> new_of) {
  for (Entry& e : entries_) e.slot = new_of[e.slot];
}

void GenomeList::PrefetchEntries() const {
  PrefetchBytes(entries_.data(), entries_.size() * sizeof(Entry));
}

void GenomeList::PrefetchWeights() const {
  for (const Entry& e : entries_) {
    const std::span<const double> w = store_->Weights(e.slot);
    PrefetchBytes(w.data(), w.size_bytes());
  }
}

std::size_t GenomeList::bytes() const {
  return entries_.capacity() * sizeof(Entry) + table_.capacity() * sizeof(GenomeId);
}

}  // namespace medea
