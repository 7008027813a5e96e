#include "replay/phylogeny_export.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>
#include <vector>

namespace medea {

std::vector<char> ExtantMask(const GenealogyTable& table) {
  std::vector<char> mask(table.size(), 0);
  // Children come after parents (ids grow), so one backward sweep marks every ancestor.
  for (auto r = static_cast<GenomeRow>(table.size()) - 1; r >= 0; --r) {
    if (table.alive_at_end(r)) mask[r] = 1;
    if (mask[r] && table.parent_row[r] >= 0) mask[table.parent_row[r]] = 1;
  }
  return mask;
}

void WriteAlifeCsv(const GenealogyTable& table, bool extant, std::ostream& out) {
  const std::vector<char> keep = extant ? ExtantMask(table) : std::vector<char>(table.size(), 1);
  out << "id,ancestor_list,origin_time,destruction_time,robot,depth,sigma\n";
  std::string line;
  for (GenomeRow r = 0; r < static_cast<GenomeRow>(table.size()); ++r) {
    if (!keep[r]) continue;
    line.clear();
    const GenomeRow p = table.parent_row[r];
    if (p >= 0) {
      fmt::format_to(std::back_inserter(line), "{},[{}],{},", table.id[r], table.id[p],
                     table.birth_time[r]);
    } else {
      fmt::format_to(std::back_inserter(line), "{},[none],{},", table.id[r], table.birth_time[r]);
    }
    if (table.end_time[r] < 0) {
      line += "inf";
    } else {
      fmt::format_to(std::back_inserter(line), "{}", table.end_time[r]);
    }
    fmt::format_to(std::back_inserter(line), ",{},{},{}\n", table.robot[r], table.depth[r],
                   table.sigma[r]);
    out << line;
  }
}

namespace {

// The extant tree as child lists over kept rows, with elided unary ancestors skipped.
struct ExtantTree {
  std::vector<std::vector<GenomeRow>> children;  // per row: kept children in the reduced tree
  std::vector<GenomeRow> roots;
};

void WriteNode(const GenealogyTable& table, const ExtantTree& tree, GenomeRow r, GenomeRow above,
               std::string* out) {
  const std::vector<GenomeRow>& kids = tree.children[r];
  if (kids.empty()) {
    fmt::format_to(std::back_inserter(*out), "{}", table.id[r]);
  } else {
    *out += '(';
    for (std::size_t i = 0; i < kids.size(); ++i) {
      if (i > 0) *out += ',';
      WriteNode(table, tree, kids[i], r, out);
    }
    // A living genome with living descendants is a leaf too, at distance 0 from its node, so
    // that the leaves are the final population.
    if (table.alive_at_end(r)) fmt::format_to(std::back_inserter(*out), ",{}:0", table.id[r]);
    // The genome at the split names the inner node, behind a letter: a bare number there reads
    // as a support value in Biopython (and in ape and dendropy by option).
    fmt::format_to(std::back_inserter(*out), "){}{}", kInnerLabelPrefix, table.id[r]);
  }
  if (above >= 0) fmt::format_to(std::back_inserter(*out), ":{}", table.depth[r] - table.depth[above]);
}

}  // namespace

std::string ExtantNewick(const GenealogyTable& table) {
  const auto n = static_cast<GenomeRow>(table.size());
  const std::vector<char> mask = ExtantMask(table);
  // Lineages below each kept row: a kept row stays a node of the reduced tree if it is extant or
  // at least two of its children are kept.
  std::vector<std::int32_t> kept_children(table.size(), 0);
  for (GenomeRow r = 0; r < n; ++r) {
    if (mask[r] && table.parent_row[r] >= 0) ++kept_children[table.parent_row[r]];
  }
  auto is_node = [&](GenomeRow r) { return table.alive_at_end(r) || kept_children[r] >= 2; };
  // For each kept row, the nearest node at or above it (its attachment point).
  std::vector<GenomeRow> node_above(table.size(), -1);
  ExtantTree tree;
  tree.children.resize(table.size());
  for (GenomeRow r = 0; r < n; ++r) {  // parents before children
    if (!mask[r]) continue;
    const GenomeRow p = table.parent_row[r];
    const GenomeRow attach = p >= 0 ? node_above[p] : -1;
    if (is_node(r)) {
      node_above[r] = r;
      if (attach >= 0) {
        tree.children[attach].push_back(r);
      } else {
        tree.roots.push_back(r);
      }
    } else {
      node_above[r] = attach;
    }
  }
  std::string out;
  for (GenomeRow root : tree.roots) {
    WriteNode(table, tree, root, -1, &out);
    out += ";\n";
  }
  return out;
}

}  // namespace medea
