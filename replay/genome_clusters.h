// The genome-space analysis of `medea genomes --pca` (replay/genome_space_run.h) in parts, so
// that the replay page and `medea frame` colour robots by the very clusters it finds:
//   1. the living genomes, sampled from a re-run at the end of each generation;
//   2. their principal components over every sampled generation, and each genome's first three
//      coordinates;
//   3. k-means on those coordinates, one generation at a time (replay/genome_space.h: maximin
//      seeds, k by the halving rule unless given).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "engine/simulation.h"
#include "replay/genome_space.h"
#include "replay/rerun.h"

namespace medea {

inline constexpr std::uint32_t kProjectedComponents = 3;

struct LivingGenome {
  std::uint32_t generation = 0;
  GenomeId genome = kNoGenome;
  RobotId robot = 0;
  double sun_distance = 0.0;  // px; NaN when the scenario has no sun
};

// The genomes the active robots carried through each sampled generation, in (generation,
// robot) order.
struct LivingGenomes {
  std::vector<LivingGenome> living;
  PointSet genomes;                        // their weights, row i for living[i]
  std::vector<std::uint32_t> generations;  // sampled, in order
};

// Appends the active robots' genomes as those of `generation`. Call it at the generation's end
// time, before its selections (replay/swarm_sampler.h's moments).
void SampleLivingGenomes(std::uint32_t generation, const Simulation& sim, LivingGenomes* out);

// Samples the living genomes at every generation end up to time t not sampled yet, going on
// with the re-run to each (stops when the re-run does).
void SampleGenerationEnds(LogRerun& rerun, Time t, LivingGenomes* living);

struct ProjectedGenomes {
  Pca pca;
  std::uint32_t projected = 0;      // coordinates per genome (<= kProjectedComponents)
  std::vector<double> coordinates;  // living x projected
};

// The components of every sampled genome and each one's coordinates. Fails with fewer than 2.
Result<ProjectedGenomes> ProjectLivingGenomes(const LivingGenomes& samples);

// Indices into `living` of generation g's genomes.
std::vector<std::size_t> MembersOf(const std::vector<LivingGenome>& living, std::uint32_t g);

// k-means on the coordinates of `members` (at least one), with k clusters or by the rule.
Clustering ClusterMembers(const ProjectedGenomes& projected,
                          const std::vector<std::size_t>& members,
                          std::optional<std::uint32_t> k);

// Every sampled generation's clusters, robot by robot: what the replay page looks up.
struct GenomeClusterTable {
  std::uint32_t robots = 0;
  std::vector<std::uint32_t> k;        // per generation; 0 when fewer than 2 genomes lived
  std::vector<std::uint8_t> cluster;   // generation-major (g x robots + r): 0 none, else 1..k
  std::vector<GenomeId> genome;        // the genome so clustered, kNoGenome for none
  std::size_t generations() const { return k.size(); }
  // Robot r's cluster at generation g if it carries `carried` there (the genome clustered), else
  // 0: a genome born after that generation's end was never clustered.
  std::uint8_t ClusterOf(std::uint32_t g, RobotId r, GenomeId carried) const;
};

// Clusters each generation of `samples` with at least 2 genomes, by the rule for k. Fails with
// fewer than 2 genomes over all generations (there are no components then).
Result<GenomeClusterTable> ClusterEveryGeneration(const LivingGenomes& samples,
                                                  std::uint32_t robots);

}  // namespace medea
