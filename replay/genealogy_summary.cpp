#include "replay/genealogy_summary.h"

#include <fmt/format.h>

#include <algorithm>

namespace medea {

std::vector<GenomeRow> RootOfEachRow(const GenealogyTable& table) {
  std::vector<GenomeRow> root(table.size(), -1);
  for (GenomeRow r = 0; r < static_cast<GenomeRow>(table.size()); ++r) {
    const GenomeRow p = table.parent_row[r];
    root[r] = p >= 0 ? root[p] : r;  // parents come before children
  }
  return root;
}

GenealogySummary Summarise(const GenealogyTable& table, Time lifetime) {
  GenealogySummary s;
  s.genomes = static_cast<std::int64_t>(table.size());
  s.last_time = table.last_time;
  const std::vector<GenomeRow> roots = RootOfEachRow(table);
  std::vector<char> root_alive(roots.size(), 0);
  for (GenomeRow r = 0; r < s.genomes; ++r) {
    if (table.parent_row[r] < 0) ++s.roots;
    s.max_depth = std::max(s.max_depth, table.depth[r]);
    if (table.alive_at_end(r)) root_alive[roots[r]] = 1;
  }
  s.lineages_alive = std::count(root_alive.begin(), root_alive.end(), 1);
  const std::vector<GenomeRow> final_rows = table.FinalPopulation();
  s.final_population = static_cast<std::int64_t>(final_rows.size());
  MrcaFinder finder;
  s.final_mrca = MrcaOf(table, final_rows, table.last_time, lifetime, &finder);
  return s;
}

std::string SummaryText(const GenealogyTable& table, const GenealogySummary& s) {
  std::string out;
  auto line = [&out](std::string_view key, const std::string& value) {
    out += fmt::format("{}: {}\n", key, value);
  };
  line("genomes", fmt::format("{}", s.genomes));
  line("roots", fmt::format("{}", s.roots));
  line("max depth", fmt::format("{}", s.max_depth));
  line("end time", fmt::format("{}", s.last_time));
  line("final population", fmt::format("{}", s.final_population));
  line("lineages alive at the end", fmt::format("{}", s.lineages_alive));
  const MrcaPoint& m = s.final_mrca;
  if (m.mrca >= 0) {
    line("mrca of the final population",
         fmt::format("genome {} (depth {}, born at time {} in robot {})", table.id[m.mrca],
                     table.depth[m.mrca], table.birth_time[m.mrca], table.robot[m.mrca]));
    line("generations back", fmt::format("{:.2f} (depth), {:.2f} (time / lifetime)",
                                         m.generations_back, m.theoretical_back));
  } else {
    line("mrca of the final population",
         s.final_population == 0 ? "none (nobody alive at the end)" : "none (no common ancestor)");
  }
  return out;
}

std::vector<GenomeRow> Lineage(const GenealogyTable& table, GenomeRow row) {
  std::vector<GenomeRow> rows;
  for (GenomeRow r = row; r >= 0; r = table.parent_row[r]) rows.push_back(r);
  return rows;
}

}  // namespace medea
