#include "replay/genome_space_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/simulation.h"
#include "engine/world.h"

namespace medea {
namespace {

std::vector<CentroidRow> CentroidRows(const LivingGenomes& samples) {
  std::vector<CentroidRow> rows;
  std::size_t i = 0;
  const std::uint32_t dims = samples.genomes.dims;
  for (std::uint32_t g : samples.generations) {
    PointSet one{dims, {}};
    for (; i < samples.living.size() && samples.living[i].generation == g; ++i) {
      one.values.insert(one.values.end(), samples.genomes.row(i), samples.genomes.row(i) + dims);
    }
    rows.push_back({g, static_cast<std::uint32_t>(one.count()), MeanDistanceToCentroid(one)});
  }
  return rows;
}

Result<Ok> Cluster(const GenomeSpaceOptions& options, const ProjectedGenomes& projected,
                   GenomeSpaceReport* report) {
  std::uint32_t g = 0;
  if (options.clusters_at) {
    g = *options.clusters_at;
  } else {
    for (const CentroidRow& row : report->centroid) {
      if (row.living >= 2) g = row.generation;
    }
  }
  const auto sampled = [&](const CentroidRow& row) { return row.generation == g; };
  if (options.clusters_at &&
      std::none_of(report->centroid.begin(), report->centroid.end(), sampled)) {
    const LogStatus& status = report->rerun.log_status;
    return Error{fmt::format("--clusters-at {}: the log ends before that generation's end ({})", g,
                             status.message.empty() ? "it stops early" : status.message)};
  }
  report->clusters_generation = g;
  report->clustered = MembersOf(report->living, g);
  const std::size_t n = report->clustered.size();
  if (n < 2) {
    return Error{fmt::format("--clusters-at {}: {} living genome{} in that generation, need at "
                             "least 2", g, n, n == 1 ? "" : "s")};
  }
  if (options.k && (*options.k < 1 || *options.k > n)) {
    return Error{fmt::format("--k {}: expected 1 to {} (the genomes of generation {})", *options.k,
                             n, g)};
  }
  report->clusters = ClusterMembers(projected, report->clustered, options.k);
  return Ok{};
}

std::string PcHeader(std::uint32_t projected) {
  std::string header;
  for (std::uint32_t c = 0; c < projected; ++c) header += fmt::format(",pc{}", c + 1);
  return header;
}

std::string Coordinates(const GenomeSpaceReport& report, std::size_t i) {
  std::string text;
  for (std::uint32_t c = 0; c < report.projected; ++c) {
    text += fmt::format(",{}", report.coordinates[i * report.projected + c]);
  }
  return text;
}

std::string Distance(double d) { return std::isnan(d) ? std::string() : fmt::format("{}", d); }

}  // namespace

Result<GenomeSpaceReport> AnalyseGenomeSpace(const GenomeSpaceOptions& options) {
  LivingGenomes samples;
  Time lifetime = 0;
  const MomentChooser choose = [&](const World& world,
                                  const LogHeader& header) -> Result<std::vector<Time>> {
    const std::uint32_t generations = world.spec().generations;
    if (options.clusters_at && *options.clusters_at >= generations) {
      return Error{fmt::format("--clusters-at {}: past the run's last generation, {}",
                               *options.clusters_at, generations - 1)};
    }
    // A branch's log holds the generations from its branch point on (the earlier are its parent's).
    if (options.clusters_at && header.is_branch() &&
        *options.clusters_at < header.branch_generation) {
      return Error{fmt::format("--clusters-at {}: before generation {}, where this branch starts "
                               "(the generations before it are its parent's)",
                               *options.clusters_at, header.branch_generation)};
    }
    samples.genomes.dims = world.controller().WeightCount();
    lifetime = world.lifetime_time();
    std::vector<Time> moments;
    for (std::uint32_t g = 0; g < generations; ++g) moments.push_back((Time{g} + 1) * lifetime);
    return moments;
  };
  const SampleCallback sample = [&](Time t, const Simulation& sim) {
    SampleLivingGenomes(static_cast<std::uint32_t>(t / lifetime - 1), sim, &samples);
  };
  Result<SamplerOutcome> outcome = RerunAndSample(options.log_path, choose, sample);
  if (!outcome) return Error{outcome.error()};
  GenomeSpaceReport report;
  report.rerun = std::move(outcome.value());
  if (report.rerun.divergence) return report;
  Result<ProjectedGenomes> projected = ProjectLivingGenomes(samples);
  if (!projected) {
    return Error{fmt::format("{}: --pca: {} living genome{} over the whole run; {}",
                             options.log_path, samples.living.size(),
                             samples.living.size() == 1 ? "" : "s", projected.error())};
  }
  report.pca = projected->pca;
  report.projected = projected->projected;
  report.coordinates = projected->coordinates;
  report.centroid = CentroidRows(samples);
  report.living = std::move(samples.living);
  report.genomes = std::move(samples.genomes);
  Result<Ok> clustered = Cluster(options, *projected, &report);
  if (!clustered) return Error{fmt::format("{}: {}", options.log_path, clustered.error())};
  return report;
}

std::string PcaCsv(const GenomeSpaceReport& report) {
  std::string csv = "generation,genome,robot" + PcHeader(report.projected) + "\n";
  for (std::size_t i = 0; i < report.living.size(); ++i) {
    const LivingGenome& g = report.living[i];
    csv += fmt::format("{},{},{}{}\n", g.generation, g.genome, g.robot, Coordinates(report, i));
  }
  return csv;
}

std::string VarianceCsv(const GenomeSpaceReport& report) {
  std::string csv = "component,variance,share,cumulative_share\n";
  double cumulative = 0.0;
  for (std::size_t c = 0; c < report.pca.variances.size(); ++c) {
    cumulative += report.pca.Share(c);
    csv += fmt::format("pc{},{},{},{}\n", c + 1, report.pca.variances[c], report.pca.Share(c),
                       cumulative);
  }
  return csv;
}

std::string CentroidCsv(const GenomeSpaceReport& report) {
  std::string csv = "generation,living,mean_distance_to_centroid\n";
  for (const CentroidRow& row : report.centroid) {
    csv += fmt::format("{},{},{}\n", row.generation, row.living,
                       row.living == 0 ? std::string() : fmt::format("{}", row.mean_distance));
  }
  return csv;
}

std::string ClustersCsv(const GenomeSpaceReport& report) {
  std::string csv = "generation,cluster,robot,genome" + PcHeader(report.projected) + ",sun_distance\n";
  for (std::size_t j = 0; j < report.clustered.size(); ++j) {
    const std::size_t i = report.clustered[j];
    const LivingGenome& g = report.living[i];
    csv += fmt::format("{},{},{},{}{},{}\n", g.generation, report.clusters.cluster[j] + 1, g.robot,
                       g.genome, Coordinates(report, i), Distance(g.sun_distance));
  }
  return csv;
}

std::string GenomeSpaceSummary(const GenomeSpaceReport& report) {
  std::string text = fmt::format("{} living genomes over {} generations, {} weights each\n",
                                 report.living.size(), report.centroid.size(), report.genomes.dims);
  text += "variance explained:";
  for (std::uint32_t c = 0; c < report.projected; ++c) {
    text += fmt::format(" pc{} {:.1f}%", c + 1, 100.0 * report.pca.Share(c));
  }
  text += "\n";
  const auto first = std::find_if(report.centroid.begin(), report.centroid.end(),
                                  [](const CentroidRow& r) { return r.living > 0; });
  const auto last = std::find_if(report.centroid.rbegin(), report.centroid.rend(),
                                 [](const CentroidRow& r) { return r.living > 0; });
  if (first != report.centroid.end()) {
    text += fmt::format("mean distance to the centroid: {:.4f} at generation {}, {:.4f} at "
                        "generation {}\n", first->mean_distance, first->generation,
                        last->mean_distance, last->generation);
  }
  text += fmt::format("generation {}: k = {}\n", report.clusters_generation, report.clusters.k);
  for (std::uint32_t k = 0; k < report.clusters.k; ++k) {
    std::string robots;
    double distance = 0.0;
    std::size_t members = 0;
    for (std::size_t j = 0; j < report.clustered.size(); ++j) {
      if (report.clusters.cluster[j] != k) continue;
      const LivingGenome& g = report.living[report.clustered[j]];
      robots += fmt::format("{}{}", robots.empty() ? "" : " ", g.robot);
      distance += g.sun_distance;
      ++members;
    }
    const double mean = distance / static_cast<double>(members);
    text += fmt::format("  cluster {}: {} robots, mean distance to the sun {}: robots {}\n", k + 1,
                        members, std::isnan(mean) ? std::string("(no sun)") : fmt::format("{:.1f} px", mean),
                        robots);
  }
  return text;
}

}  // namespace medea
