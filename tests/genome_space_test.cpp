// Genome space (replay/genome_space.h): principal components against known answers, k-means
// and its rule for k, `medea genomes --pca`'s analysis of a real log, and the per-generation
// clusters the viewer shows (replay/genome_clusters.h).
#include <catch2/catch.hpp>
#include <cmath>

#include "numeric/random_stream.h"
#include "replay/genome_clusters.h"
#include "replay/genome_space.h"
#include "replay/genome_space_run.h"
#include "replay/rerun.h"
#include "replay_test_util.h"

namespace medea {
namespace {

// `n` points along `direction` (unit), spread over [-1, 1] along it, with noise of `noise` in
// every coordinate, from a fixed stream.
PointSet AlongDirection(const std::vector<double>& direction, int n, double noise) {
  RandomStream stream(7, RandomPurpose::kPlacement, 0);
  PointSet points{static_cast<std::uint32_t>(direction.size()), {}};
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * i / (n - 1) - 1.0;
    for (double d : direction) points.values.push_back(0.3 + t * d + noise * stream.Normal());
  }
  return points;
}

std::vector<double> Unit(std::vector<double> v) {
  double norm = 0.0;
  for (double x : v) norm += x * x;
  for (double& x : v) x /= std::sqrt(norm);
  return v;
}

// Three well-separated blobs of `per` points in 3-D.
PointSet Blobs(int per) {
  RandomStream stream(11, RandomPurpose::kPlacement, 1);
  const double centres[3][3] = {{0, 0, 0}, {5, 0, 0}, {0, 5, 5}};
  PointSet points{3, {}};
  for (int i = 0; i < 3 * per; ++i) {
    const double* c = centres[i % 3];
    for (int d = 0; d < 3; ++d) points.values.push_back(c[d] + 0.2 * stream.Normal());
  }
  return points;
}

TEST_CASE("genomes along one direction give pc1 along it", "[genome_space]") {
  const std::vector<double> direction = Unit({1, -2, 0.5, 3, 0, 1, -1, 2});
  const PointSet points = AlongDirection(direction, 200, 0.01);
  Result<Pca> pca = PrincipalComponents(points);
  REQUIRE(pca.ok());
  CHECK(pca->Share(0) > 0.99);
  double dot = 0.0;
  for (std::size_t d = 0; d < direction.size(); ++d) dot += pca->components[d] * direction[d];
  CHECK(std::abs(dot) > 0.9999);
  CHECK(dot > 0);  // the sign rule: the largest coordinate (the 4th, +3) is positive
  for (std::size_t c = 1; c < pca->variances.size(); ++c) {
    CHECK(pca->variances[c] <= pca->variances[c - 1]);
  }
  // Projections: the first coordinate runs along t, the centre projects to about 0.
  const std::vector<double> end = Project(*pca, points.row(199), 3);
  const std::vector<double> start = Project(*pca, points.row(0), 3);
  CHECK(end[0] == Approx(1.0).margin(0.05));
  CHECK(start[0] == Approx(-1.0).margin(0.05));
  CHECK(std::abs(end[1]) < 0.05);
}

TEST_CASE("principal components need two genomes", "[genome_space]") {
  PointSet one{3, {0.1, 0.2, 0.3}};
  Result<Pca> pca = PrincipalComponents(one);
  REQUIRE_FALSE(pca.ok());
  CHECK_THAT(pca.error(), Catch::Contains("at least 2"));
}

TEST_CASE("the distance to the centroid of points on a circle is its radius", "[genome_space]") {
  PointSet circle{2, {}};
  for (int i = 0; i < 8; ++i) {
    circle.values.push_back(1.0 + 2.0 * std::cos(i * M_PI / 4));
    circle.values.push_back(-3.0 + 2.0 * std::sin(i * M_PI / 4));
  }
  CHECK(MeanDistanceToCentroid(circle) == Approx(2.0));
  CHECK(MeanDistanceToCentroid(PointSet{2, {}}) == 0.0);
}

TEST_CASE("k-means finds three separated blobs and the rule chooses k = 3", "[genome_space]") {
  const PointSet points = Blobs(20);
  const Clustering chosen = ChooseClusters(points);
  REQUIRE(chosen.k == 3);
  // Points i, i + 3, i + 6, ... come from the same blob: one cluster each, numbered by the
  // lowest point index.
  for (std::size_t i = 0; i < points.count(); ++i) CHECK(chosen.cluster[i] == i % 3);
  const Clustering again = KMeans(points, 3);
  CHECK(again.cluster == chosen.cluster);
  CHECK(again.within == chosen.within);  // bit for bit
}

TEST_CASE("one round blob stays one cluster", "[genome_space]") {
  RandomStream stream(13, RandomPurpose::kPlacement, 2);
  PointSet blob{3, {}};
  for (int i = 0; i < 3 * 60; ++i) blob.values.push_back(stream.Normal());
  CHECK(ChooseClusters(blob).k == 1);
  PointSet same{2, {1, 1, 1, 1, 1, 1}};
  CHECK(ChooseClusters(same).k == 1);  // identical points: no split
}

TEST_CASE("genome space of a real two_suns log", "[genome_space]") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 4);
  const std::string path = testing::ReplayTempPath("genomes.mlog");
  testing::WriteEvents(path, testing::RunHeader(spec, 5), testing::RunEvents(spec, 5));
  GenomeSpaceOptions options;
  options.log_path = path;
  Result<GenomeSpaceReport> report = AnalyseGenomeSpace(options);
  REQUIRE(report.ok());
  REQUIRE(report->centroid.size() == 4);
  std::size_t living = 0;
  for (const CentroidRow& row : report->centroid) living += row.living;
  CHECK(living == report->living.size());
  CHECK(report->projected == 3);
  CHECK(report->clusters_generation == 3);
  CHECK(report->clusters.k >= 1);
  const std::string csv = PcaCsv(*report);
  CHECK(csv.rfind("generation,genome,robot,pc1,pc2,pc3\n", 0) == 0);
  CHECK(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) == living + 1);
  double shares = 0.0;
  for (std::size_t c = 0; c < report->pca.variances.size(); ++c) shares += report->pca.Share(c);
  CHECK(shares == Approx(1.0));
  Result<GenomeSpaceReport> again = AnalyseGenomeSpace(options);
  REQUIRE(again.ok());
  CHECK(PcaCsv(*again) == csv);
  CHECK(ClustersCsv(*again) == ClustersCsv(*report));

  options.clusters_at = 9;
  Result<GenomeSpaceReport> past = AnalyseGenomeSpace(options);
  REQUIRE_FALSE(past.ok());
  CHECK_THAT(past.error(), Catch::Contains("past the run's last generation"));
}

// The clusters `medea view` ships and `medea frame --colour cluster` draws (sampled at every
// generation end of one re-run) are, generation by generation, those of `medea genomes --pca
// --clusters-at G`.
TEST_CASE("every generation's clusters are those of genomes --pca at that generation",
          "[genome_space]") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 4);
  const std::string path = testing::ReplayTempPath("genome_clusters.mlog");
  testing::WriteEvents(path, testing::RunHeader(spec, 5), testing::RunEvents(spec, 5));
  Result<std::unique_ptr<LogRerun>> rerun = LogRerun::Open(path, {});
  REQUIRE(rerun.ok());
  REQUIRE((*rerun)->Start(nullptr).ok());
  LivingGenomes living;
  SampleGenerationEnds(**rerun, (*rerun)->world().end_time(), &living);
  REQUIRE(living.generations.size() == 4);
  Result<GenomeClusterTable> table = ClusterEveryGeneration(living, spec.robot_count);
  REQUIRE(table.ok());
  std::size_t compared = 0;
  for (std::uint32_t g = 0; g < 4; ++g) {
    GenomeSpaceOptions options;
    options.log_path = path;
    options.clusters_at = g;
    Result<GenomeSpaceReport> report = AnalyseGenomeSpace(options);
    if (!report.ok()) {  // fewer than 2 genomes then: nothing clustered
      CHECK(table->k[g] == 0);
      continue;
    }
    CHECK(table->k[g] == report->clusters.k);
    std::vector<std::uint8_t> expected(spec.robot_count, 0);
    for (std::size_t j = 0; j < report->clustered.size(); ++j) {
      const LivingGenome& genome = report->living[report->clustered[j]];
      expected[genome.robot] = static_cast<std::uint8_t>(report->clusters.cluster[j] + 1);
      CHECK(table->ClusterOf(g, genome.robot, genome.genome) == expected[genome.robot]);
      CHECK(table->ClusterOf(g, genome.robot, genome.genome + 100000) == 0);  // another genome
      ++compared;
    }
    for (RobotId r = 0; r < spec.robot_count; ++r) {
      CHECK(table->cluster[std::size_t{g} * spec.robot_count + r] == expected[r]);
    }
  }
  CHECK(compared > 0);
}

TEST_CASE("clusters need two genomes over the run", "[genome_space]") {
  LivingGenomes one;
  one.genomes = PointSet{2, {0.1, 0.2}};
  one.living = {LivingGenome{0, 7, 3, 1.0}};
  one.generations = {0};
  CHECK_FALSE(ClusterEveryGeneration(one, 4).ok());
}

}  // namespace
}  // namespace medea
