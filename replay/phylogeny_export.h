// A GenealogyTable in the standard forms of phylogenetics tools (docs/genealogy.md).
//
// ALife data standard phylogeny CSV (https://alife-data-standards.github.io/alife-data-standards/
// phylogeny.html), one row per genome in id order:
//   id,ancestor_list,origin_time,destruction_time,robot,depth,sigma
//   0,[none],0,400000,3,0,0.1
//   117,[0],400000,inf,3,1,0.135
// ancestor_list is [none] for a root or [parent]; a parent that is not in the table (the source
// genomes of a battle log) is written [none] too, so that every listed ancestor is a row.
// Times are in the log's units (1000 per step); destruction_time is "inf" for genomes alive at
// the end, as the standard asks. `extant` keeps only genomes alive at the end and their
// ancestors.
//
// Newick of the extant tree: the leaves are exactly the genomes alive at the end, labelled with
// their genome ids; the inner nodes are the ancestors where lineages branch (ancestors with one
// extant lineage below them are elided, their branch lengths added up), labelled "g" and their
// genome id. A genome alive at the end with living descendants is an inner node and also a
// zero-length leaf beside its children: "(7:2,9:1,4:0)g4". Branch lengths are generations (depth
// differences); roots have no branch length. A forest gives one tree per root, one per line, each
// ended by ';'. Empty text if nobody is alive at the end.
#pragma once

#include <iosfwd>
#include <string>

#include "replay/genealogy_table.h"

namespace medea {

void WriteAlifeCsv(const GenealogyTable& table, bool extant, std::ostream& out);

// Rows that are alive at the end or ancestors of one, as a flag per row.
std::vector<char> ExtantMask(const GenealogyTable& table);

inline constexpr char kInnerLabelPrefix = 'g';
std::string ExtantNewick(const GenealogyTable& table);

}  // namespace medea
