#include "replay/lineage_branches.h"

#include <algorithm>

namespace medea {
namespace {

// Per row: whether the row or one of its descendants is alive at the end. Parents come before
// their children in a table, so one backward pass propagates the flags up.
std::vector<char> HoldsLiving(const GenealogyTable& table) {
  std::vector<char> holds(table.size(), 0);
  for (std::size_t r = table.size(); r-- > 0;) {
    if (table.alive_at_end(static_cast<GenomeRow>(r))) holds[r] = 1;
    const GenomeRow parent = table.parent_row[r];
    if (holds[r] && parent >= 0) holds[static_cast<std::size_t>(parent)] = 1;
  }
  return holds;
}

// Per row, its children that hold living genomes, in row order (compressed rows).
struct LivingChildren {
  std::vector<std::size_t> start;  // size + 1
  std::vector<GenomeRow> rows;
  std::size_t Count(GenomeRow r) const { return start[r + 1] - start[r]; }
};

LivingChildren ChildrenHoldingLiving(const GenealogyTable& table, const std::vector<char>& holds) {
  LivingChildren children;
  children.start.assign(table.size() + 1, 0);
  for (std::size_t r = 0; r < table.size(); ++r) {
    if (holds[r] && table.parent_row[r] >= 0) ++children.start[table.parent_row[r] + 1];
  }
  for (std::size_t r = 0; r < table.size(); ++r) children.start[r + 1] += children.start[r];
  children.rows.resize(children.start.back());
  std::vector<std::size_t> next(children.start.begin(), children.start.end() - 1);
  for (std::size_t r = 0; r < table.size(); ++r) {
    if (holds[r] && table.parent_row[r] >= 0) {
      children.rows[next[table.parent_row[r]]++] = static_cast<GenomeRow>(r);
    }
  }
  return children;
}

}  // namespace

LineageBranches FindLineageBranches(const GenealogyTable& table) {
  const std::vector<char> holds = HoldsLiving(table);
  const LivingChildren children = ChildrenHoldingLiving(table, holds);
  LineageBranches result;
  for (GenomeRow root : table.Roots()) {
    if (!holds[root]) continue;
    GenomeRow ancestor = root;
    while (children.Count(ancestor) == 1 && !table.alive_at_end(ancestor)) {
      ancestor = children.rows[children.start[ancestor]];
    }
    if (children.Count(ancestor) == 0) {
      result.tops.push_back(ancestor);
      continue;
    }
    for (std::size_t i = children.start[ancestor]; i < children.start[ancestor + 1]; ++i) {
      result.tops.push_back(children.rows[i]);
    }
  }
  std::sort(result.tops.begin(), result.tops.end());
  result.branch.assign(table.size(), -1);
  for (std::size_t b = 0; b < result.tops.size(); ++b) {
    result.branch[result.tops[b]] = static_cast<std::int32_t>(b);
  }
  for (std::size_t r = 0; r < table.size(); ++r) {
    const GenomeRow parent = table.parent_row[r];
    if (result.branch[r] < 0 && parent >= 0) result.branch[r] = result.branch[parent];
  }
  return result;
}

}  // namespace medea
