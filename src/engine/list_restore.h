// ListRestore: refills the genome lists and their store from a snapshot's entries.
//
// A snapshot writes each entry's weights in full (its layout predates the store). Reading them
// back, the entries of one genome id share one slot again, as they did in the run, and the
// entries of a genome a robot carries share that robot's slot: an id names one set of weights
// for good, so an entry of the id with other weights is a damaged snapshot. A restored run
// therefore keeps as few copies as the uninterrupted one.
#pragma once

#include <span>
#include <unordered_map>
#include <vector>

#include "common/ids.h"
#include "engine/genome_list.h"
#include "engine/robot_table.h"

namespace medea {

class ListRestore {
 public:
  // REQUIRES: robots' genome ids and weights are restored already.
  explicit ListRestore(RobotTable& robots);
  ListRestore(const ListRestore&) = delete;
  ListRestore& operator=(const ListRestore&) = delete;
  // Drops this object's own references, so that each slot ends with one per holder.
  ~ListRestore();

  // Appends an entry to list; false if the snapshot contradicts itself (a repeated id in one
  // list, a list over its cap, or an id seen before with other weights).
  bool Add(GenomeList& list, const GenomeCopy& copy, std::span<const double> weights);

 private:
  RobotTable& robots_;
  // Lookups only, never iterated: the slot each id got, holding one reference of this object's.
  std::unordered_map<GenomeId, GenomeSlot> slot_of_;
  std::vector<GenomeSlot> held_;  // those references, in the order taken
};

}  // namespace medea
