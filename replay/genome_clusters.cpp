#include "replay/genome_clusters.h"

#include <algorithm>
#include <limits>

#include "common/check.h"
#include "engine/world.h"

namespace medea {

void SampleLivingGenomes(std::uint32_t generation, const Simulation& sim, LivingGenomes* out) {
  const RobotTable& robots = sim.robots();
  const ScenarioSpec& spec = sim.world().spec();
  const bool sun = !spec.sun_positions.empty();
  const Vec2 sun_at = sun ? spec.sun_positions[sim.sun_index()] : Vec2{};
  out->genomes.dims = static_cast<std::uint32_t>(robots.weight_count);
  out->generations.push_back(generation);
  for (RobotId r = 0; r < robots.count; ++r) {
    if (!robots.active[r]) continue;
    const double distance =
        sun ? Length(robots.position[r] - sun_at) : std::numeric_limits<double>::quiet_NaN();
    out->living.push_back({generation, robots.genome[r], r, distance});
    const std::span<const double> w = robots.Weights(r);
    out->genomes.values.insert(out->genomes.values.end(), w.begin(), w.end());
  }
}

void SampleGenerationEnds(LogRerun& rerun, Time t, LivingGenomes* living) {
  const Time lifetime = rerun.world().lifetime_time();
  const std::uint32_t generations = rerun.world().spec().generations;
  for (auto g = static_cast<std::uint32_t>(living->generations.size()); g < generations; ++g) {
    const Time end = (Time{g} + 1) * lifetime;
    if (end > t) return;
    rerun.RunUntil(end);
    if (rerun.stopped()) return;
    SampleLivingGenomes(g, rerun.simulation(), living);
  }
}

Result<ProjectedGenomes> ProjectLivingGenomes(const LivingGenomes& samples) {
  Result<Pca> pca = PrincipalComponents(samples.genomes);
  if (!pca) return Error{pca.error()};
  ProjectedGenomes out;
  out.pca = std::move(pca.value());
  out.projected = std::min(kProjectedComponents, samples.genomes.dims);
  for (std::size_t i = 0; i < samples.living.size(); ++i) {
    const std::vector<double> c = Project(out.pca, samples.genomes.row(i), out.projected);
    out.coordinates.insert(out.coordinates.end(), c.begin(), c.end());
  }
  return out;
}

std::vector<std::size_t> MembersOf(const std::vector<LivingGenome>& living, std::uint32_t g) {
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < living.size(); ++i) {
    if (living[i].generation == g) members.push_back(i);
  }
  return members;
}

Clustering ClusterMembers(const ProjectedGenomes& projected,
                          const std::vector<std::size_t>& members,
                          std::optional<std::uint32_t> k) {
  PointSet leading{projected.projected, {}};
  for (std::size_t i : members) {
    const double* c = projected.coordinates.data() + i * projected.projected;
    leading.values.insert(leading.values.end(), c, c + projected.projected);
  }
  return k ? KMeans(leading, *k) : ChooseClusters(leading);
}

std::uint8_t GenomeClusterTable::ClusterOf(std::uint32_t g, RobotId r, GenomeId carried) const {
  if (g >= generations() || r >= robots) return 0;
  const std::size_t at = std::size_t{g} * robots + r;
  return genome[at] == carried ? cluster[at] : 0;
}

Result<GenomeClusterTable> ClusterEveryGeneration(const LivingGenomes& samples,
                                                  std::uint32_t robots) {
  Result<ProjectedGenomes> projected = ProjectLivingGenomes(samples);
  if (!projected) return Error{projected.error()};
  GenomeClusterTable table;
  table.robots = robots;
  const std::size_t generations = samples.generations.size();
  table.k.assign(generations, 0);
  table.cluster.assign(generations * robots, 0);
  table.genome.assign(generations * robots, kNoGenome);
  for (std::size_t s = 0; s < generations; ++s) {
    const std::uint32_t g = samples.generations[s];
    MEDEA_CHECK(g == s);  // sampled from generation 0, one after the other
    const std::vector<std::size_t> members = MembersOf(samples.living, g);
    if (members.size() < 2) continue;
    const Clustering clusters = ClusterMembers(*projected, members, std::nullopt);
    table.k[g] = clusters.k;
    for (std::size_t j = 0; j < members.size(); ++j) {
      const LivingGenome& living = samples.living[members[j]];
      const std::size_t at = std::size_t{g} * robots + living.robot;
      table.cluster[at] = static_cast<std::uint8_t>(clusters.cluster[j] + 1);
      table.genome[at] = living.genome;
    }
  }
  return table;
}

}  // namespace medea
