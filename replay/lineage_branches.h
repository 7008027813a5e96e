// The branches of a run's final population tree, for colouring genomes by lineage.
//
// For each root with a genome alive at the end, go down from the root to the most recent common
// ancestor of its living descendants (the first genome with two or more child subtrees holding
// living genomes, or a living genome itself). Each child subtree of that ancestor holding living
// genomes is a branch; a lone living genome with no living descendants is a branch of its own.
// Branches are numbered in the order of their top genome's row, so colours do not depend on
// anything but the genealogy. Every genome descending from (or being) a branch's top belongs to
// that branch; the others, the common ancestors among them, belong to none.
#pragma once

#include <cstdint>
#include <vector>

#include "replay/genealogy_table.h"

namespace medea {

struct LineageBranches {
  std::vector<GenomeRow> tops;       // the top row of each branch, in row order
  std::vector<std::int32_t> branch;  // per row: its branch, or -1
};

LineageBranches FindLineageBranches(const GenealogyTable& table);

}  // namespace medea
