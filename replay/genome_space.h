// Genome space: principal components of a set of genomes (weight vectors), distances to a
// centroid, and k-means clusters with a rule for k (docs/genome_space.md).
//
// Deterministic on every build: sums run in index order in our own loops, and the one Eigen call
// (the symmetric eigensolver of the covariance matrix) is compiled with EIGEN_DONT_VECTORIZE and
// -ffp-contract=off, so it is a fixed sequence of scalar IEEE operations; each component's sign
// is fixed (its largest coordinate positive). The same genomes give the same bits with gcc -O0
// and clang -O3 -march=native (tools/cross_build_check.sh compares the outputs).
#pragma once

#include <cstdint>
#include <vector>

#include "common/result.h"

namespace medea {

// Row-major points: count x dims.
struct PointSet {
  std::uint32_t dims = 0;
  std::vector<double> values;
  std::size_t count() const { return dims == 0 ? 0 : values.size() / dims; }
  const double* row(std::size_t i) const { return values.data() + i * dims; }
};

struct Pca {
  std::uint32_t dims = 0;
  std::vector<double> mean;        // dims
  std::vector<double> components;  // dims x dims, row c is component c, leading first
  std::vector<double> variances;   // per component, descending
  double total_variance = 0.0;     // their sum, the trace of the covariance
  double Share(std::size_t c) const { return total_variance > 0 ? variances[c] / total_variance : 0.0; }
};

// Principal components of the points' covariance (divided by count - 1). Fails with fewer than 2
// points or no dimension.
Result<Pca> PrincipalComponents(const PointSet& points);

// The first `k` coordinates of `point` in the components' basis (after centring on the mean).
std::vector<double> Project(const Pca& pca, const double* point, std::uint32_t k);

// Mean Euclidean distance of the points to their centroid; 0 for no point.
double MeanDistanceToCentroid(const PointSet& points);

struct Clustering {
  std::uint32_t k = 0;
  std::vector<std::uint32_t> cluster;  // per point, 0..k-1
  std::vector<double> centres;         // k x dims
  double within = 0.0;                 // sum of squared distances to the centres
};

// Lloyd's k-means from maximin seeds: the point farthest from the centroid, then repeatedly the
// point farthest from every seed chosen (ties: the lowest index); until no point changes cluster
// (at most 100 rounds). Clusters are numbered by their lowest point index. REQUIRES: 1 <= k <=
// points.count().
Clustering KMeans(const PointSet& points, std::uint32_t k);

// The rule for k: start at 1 and add a cluster while one more removes at least half of the
// within-cluster sum of squares (W(k + 1) <= W(k) / 2), up to max_k (and the point count).
inline constexpr std::uint32_t kMaxClusters = 6;
Clustering ChooseClusters(const PointSet& points, std::uint32_t max_k = kMaxClusters);

}  // namespace medea
