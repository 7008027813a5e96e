// `medea genomes LOG --pca`: writes the genome space of a logged run (replay/genome_space_run.h)
// as CSV files and a gnuplot figure beside BASE, and prints the variance explained, the
// convergence and the clusters. Exit codes: 0 written, 1 the re-run diverged from the log or a
// file cannot be written (or gnuplot fails), 2 bad input.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace medea {

struct GenomesCommandOptions {
  std::string log_path;
  bool pca = false;
  std::string out_base;  // default: genomes beside the log
  std::optional<std::uint32_t> clusters_at;
  std::optional<std::uint32_t> k;
  std::string gnuplot = "gnuplot";
};
int GenomesCommand(const GenomesCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
