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
  slots_.clear();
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

void GenomeList::Grow() {
  const std::size_t size = std::max(kMinTable, 2 * table_.size());
  table_.assign(size, kNoGenome);
  const std::size_t mask = size - 1;
  for (const GenomeCopy& copy : entries_) {
    std::size_t i = Home(copy.id);
    while (table_[i] != kNoGenome) i = (i + 1) & mask;
    table_[i] = copy.id;
  }
}

bool GenomeList::Offer(const GenomeCopy& copy, GenomeSlot slot) {
  if (Full() || copy.id == kNoGenome) return false;
  if (2 * (entries_.size() + 1) > table_.size()) Grow();
  const std::size_t mask = table_.size() - 1;
  std::size_t i = Home(copy.id);
  for (; table_[i] != kNoGenome; i = (i + 1) & mask) {
    if (table_[i] == copy.id) return false;
  }
  table_[i] = copy.id;
  store_->Retain(slot);
  entries_.push_back(copy);
  slots_.push_back(slot);
  return true;
}

void GenomeList::Clear() {
  for (GenomeSlot slot : slots_) store_->Release(slot);
  entries_.clear();
  slots_.clear();
  // Keep the table's room for the next generation, which meets about as many genomes.
  std::fill(table_.begin(), table_.end(), kNoGenome);
}

std::size_t GenomeList::bytes() const {
  return entries_.capacity() * sizeof(GenomeCopy) + slots_.capacity() * sizeof(GenomeSlot) +
         table_.capacity() * sizeof(GenomeId);
}

}  // namespace medea
