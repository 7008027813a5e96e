// GenomeList: the genomes a robot received during its current generation (docs/model.md,
// "Genome list").
//
// Keyed by genome id: the first reception of an id is kept, later ones change nothing. With a
// cap, a full list refuses new ids (first-met-first-served). Entries keep their arrival order,
// which is deterministic because receptions happen in event order. An entry keeps its own
// sigma, sender and depth, and refers to the genome's weights in a GenomeStore (a genome's
// weights never change once born, so one copy serves every list that received it).
//
// The ids are also kept in a small open-addressing hash, so that "is this genome here already"
// costs O(1) on average whatever the list's length. The hash is at most three quarters full
// (eight ids fill a cache line, so a probe seldom leaves the line it starts in), so it grows with
// the list and never with the swarm.
//
// Memory: an entry takes 28 bytes (GenomeCopy's 24 without its padding, and the slot), plus 8 to
// 16 in the hash. Clear keeps the room for the next generation, which meets about as many genomes,
// but gives back room that this generation used under a quarter of, so that a list follows its
// recent generations rather than its largest (a clustered swarm hears many more).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "engine/genome_store.h"
#include "engine/prefetch_line.h"

namespace medea {

struct GenomeCopy {
  GenomeId id = kNoGenome;
  RobotId sender = 0;
  double sigma = 0.0;
  std::uint32_t depth = 0;
};

class GenomeList {
 public:
  GenomeList() = default;
  // Entries hold references in the store: a copy would hold them without counting them.
  GenomeList(const GenomeList&) = delete;
  GenomeList& operator=(const GenomeList&) = delete;
  GenomeList(GenomeList&&) = default;
  GenomeList& operator=(GenomeList&&) = default;

  // REQUIRES: store outlives the list and any Clear or Offer. max_size 0 means unbounded.
  // Forgets the entries without releasing them (the store is taken to be new).
  void Configure(GenomeStore* store, std::uint32_t max_size);

  bool Contains(GenomeId id) const;
  bool Full() const { return max_size_ != 0 && entries_.size() >= max_size_; }

  // Stores an entry referring to slot's weights unless its id is already here (or kNoGenome) or
  // the list is full; a stored entry takes one reference to slot. Returns true if stored.
  bool Offer(const GenomeCopy& copy, GenomeSlot slot);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  GenomeCopy entry(std::size_t i) const {
    const Entry& e = entries_[i];
    return GenomeCopy{e.id, e.sender, e.sigma, e.depth};
  }
  GenomeSlot slot(std::size_t i) const { return entries_[i].slot; }
  // Valid while the entry is in the list, until the store renumbers its slots.
  std::span<const double> weights(std::size_t i) const { return store_->Weights(slot(i)); }
  // Asks the memory for the entries, then (once they have arrived: a later call) for the weights
  // they refer to, for a pass over the whole list.
  void PrefetchEntries() const;
  void PrefetchWeights() const;
  // Drops every entry and its reference.
  void Clear();
  // The store renumbered its slots (GenomeStore::Renumber): new_of[old] is each slot's number now.
  void RenumberSlots(std::span<const GenomeSlot> new_of);

  // Heap bytes held by the list itself (not the weights it refers to), counting capacity.
  std::size_t bytes() const;

 private:
  static constexpr std::size_t kMinTable = 8;    // slots; a power of two
  static constexpr std::size_t kMinEntries = 8;  // room Clear never gives back

#pragma pack(push, 4)
  struct Entry {
    GenomeId id;
    double sigma;
    RobotId sender;
    std::uint32_t depth;
    GenomeSlot slot;
  };
#pragma pack(pop)
  static_assert(sizeof(Entry) == 28);

  std::size_t Home(GenomeId id) const;
  static bool Crowded(std::size_t entries, std::size_t table) { return 4 * entries > 3 * table; }
  void Rehash(std::size_t table_size);
  void ShrinkForNextGeneration();

  GenomeStore* store_ = nullptr;
  std::uint32_t max_size_ = 0;
  std::vector<Entry> entries_;
  // The entries' ids, linear probing, kNoGenome where empty; at most three quarters full.
  std::vector<GenomeId> table_;
};

}  // namespace medea
