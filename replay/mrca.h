// Most recent common ancestors over a GenealogyTable (docs/model.md, "Identity and genealogy";
// docs/genealogy.md).
//
// The MRCA of a set of genomes is found as tskit does it: keep the set of distinct lineages,
// repeatedly replace the deepest one by its parent (lineages that meet merge), and stop when one
// lineage is left, which is the MRCA. A genome counts as its own ancestor, so the MRCA of {a} is
// a, and of {a, its child} is a. When the deepest lineage is a root while others are left, the
// set has no common ancestor (a forest: several initial genomes, restarts). Each step costs
// O(log n) for n lineages; a set coalesces in a few tens of generations in practice.
//
// "Generations back" is the depth difference between the set and its MRCA (mean, over the set);
// "theoretical generations back" is (t - MRCA birth time) / lifetime, t being the time the set
// is taken at, as the original study reports it.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "replay/genealogy_table.h"

namespace medea {

class MrcaFinder {
 public:
  // The MRCA row of `rows` (duplicates allowed), or -1 if they have no common ancestor or
  // `rows` is empty. Scratch is reused between calls.
  GenomeRow Find(const GenealogyTable& table, std::span<const GenomeRow> rows);

 private:
  std::vector<std::pair<std::int32_t, GenomeRow>> heap_;  // (depth, row), deepest on top
};

// The MRCA of the genomes alive at one time.
struct MrcaPoint {
  Time time = 0;
  std::int64_t living = 0;
  GenomeRow mrca = -1;          // -1: no common ancestor (or nobody alive)
  std::int32_t depth_min = 0;   // of the living genomes
  std::int32_t depth_max = 0;
  double generations_back = 0;  // mean living depth - MRCA depth (when mrca >= 0)
  double theoretical_back = 0;  // (time - MRCA birth time) / lifetime (when mrca >= 0)
};

// The living genomes at `time`, in id order.
std::vector<GenomeRow> LivingAt(const GenealogyTable& table, Time time);

// MRCA of `rows`, taken at `time`. REQUIRES: lifetime > 0.
MrcaPoint MrcaOf(const GenealogyTable& table, std::span<const GenomeRow> rows, Time time,
                 Time lifetime, MrcaFinder* finder);

// One point per generation boundary k * lifetime, for k = 0 .. last_time / lifetime, in one
// sweep over births and ends (the living set is updated, not recomputed). REQUIRES: births in
// the table are in time order (they are in any log), lifetime > 0.
std::vector<MrcaPoint> MrcaSeries(const GenealogyTable& table, Time lifetime);

}  // namespace medea
