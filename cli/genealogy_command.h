// `medea genealogy LOG`: lineage tables, MRCA over time, exports and relatedness from a log
// alone, with no re-run (replay/genealogy_table.h, replay/mrca.h, replay/phylogeny_export.h,
// replay/relatedness.h; docs/genealogy.md). Exit 0; 1 if an output file cannot be written; 2 on
// bad input (a log that cannot be read or is corrupt, an unknown genome id, a time out of range).
// Every input is checked before any file is written.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace medea {

struct GenealogyCommandOptions {
  std::string log_path;
  bool mrca = false;                  // the MRCA series as CSV
  std::string csv_out;                // the file of --mrca's or --lineage's CSV; empty: stdout
  std::optional<std::int64_t> at;     // MRCA of the living genomes at this time
  std::optional<std::uint32_t> at_generation;  // the same at this generation's start (G x L)
  std::optional<std::int64_t> lineage;  // ancestors of this genome id
  std::string alife_out;              // ALife standard phylogeny CSV
  bool extant = false;                //   pruned to the ancestors of the final population
  std::string newick_out;             // Newick of the extant tree
  std::string relatedness_out;        // relatedness per generation, CSV
  std::uint32_t pairs = 100;          //   random pairs per generation
  std::optional<std::uint64_t> seed;  //   for the random pairs; default: the log's seed
  bool timing = false;                // phase timings on err
};

// The summary of the genealogy goes to `out` unless a query's answer does: --at's MRCA, or
// --mrca's or --lineage's CSV without --out. One query's answer per stream: two on `out`, or
// --mrca with --lineage (one --out), is bad input.
int GenealogyCommand(const GenealogyCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
