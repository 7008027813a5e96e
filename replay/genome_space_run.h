// `medea genomes LOG --pca`: the genome space of a logged run (replay/genome_space.h), from the
// genomes and poses of a re-run (replay/swarm_sampler.h) at the end of every generation.
//
// The living genomes of generation g are those the active robots carried through it, taken at
// its end. The components are those of every living genome of the whole run; each generation's
// genomes are projected onto them, and their mean distance to their own centroid (in the full
// weight space) says whether the population converges. The genomes of one generation are
// clustered by k-means on the leading components, and each cluster's robots are given with their
// mean distance to the sun, to compare genome clusters with behavioural groups.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "replay/genome_clusters.h"
#include "replay/genome_space.h"
#include "replay/swarm_sampler.h"

namespace medea {

struct GenomeSpaceOptions {
  std::string log_path;
  std::optional<std::uint32_t> clusters_at;  // default: the last generation with 2 genomes
  std::optional<std::uint32_t> k;            // default: the rule of ChooseClusters
};

struct CentroidRow {
  std::uint32_t generation = 0;
  std::uint32_t living = 0;
  double mean_distance = 0.0;
};

struct GenomeSpaceReport {
  SamplerOutcome rerun;
  std::vector<LivingGenome> living;  // in (generation, robot) order
  PointSet genomes;                  // their weights, row i for living[i]
  Pca pca;
  std::uint32_t projected = 0;       // components per genome in `coordinates` (<= 3)
  std::vector<double> coordinates;   // living x projected
  std::vector<CentroidRow> centroid; // one per generation sampled
  std::uint32_t clusters_generation = 0;
  std::vector<std::size_t> clustered;  // indices into living, of clusters_generation
  Clustering clusters;                 // over `clustered`, on their coordinates
};

// Fails (a message naming the log) on a log that cannot be read, fewer than 2 living genomes
// over the run or at `clusters_at`, a generation out of range, or k out of range. A diverging
// re-run is a report with `rerun.divergence` and nothing else.
Result<GenomeSpaceReport> AnalyseGenomeSpace(const GenomeSpaceOptions& options);

// The output tables (docs/genome_space.md lists their columns).
std::string PcaCsv(const GenomeSpaceReport& report);       // generation,genome,robot,pc1,pc2,pc3
std::string VarianceCsv(const GenomeSpaceReport& report);  // component,variance,share,cumulative
std::string CentroidCsv(const GenomeSpaceReport& report);  // generation,living,mean_distance...
std::string ClustersCsv(const GenomeSpaceReport& report);  // cluster,robot,genome,pc..,sun_distance
// Lines for the terminal: the variance explained, the convergence, each cluster.
std::string GenomeSpaceSummary(const GenomeSpaceReport& report);

}  // namespace medea
