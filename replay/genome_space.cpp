#include "replay/genome_space.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#ifndef EIGEN_DONT_VECTORIZE
#error "genome_space.cpp must be built with EIGEN_DONT_VECTORIZE (see genome_space.h)"
#endif

namespace medea {
namespace {

double SquaredDistance(const double* a, const double* b, std::uint32_t dims) {
  double sum = 0.0;
  for (std::uint32_t d = 0; d < dims; ++d) {
    const double diff = a[d] - b[d];
    sum += diff * diff;
  }
  return sum;
}

std::vector<double> Centroid(const PointSet& points) {
  std::vector<double> mean(points.dims, 0.0);
  const std::size_t n = points.count();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t d = 0; d < points.dims; ++d) mean[d] += points.row(i)[d];
  }
  for (double& m : mean) m /= static_cast<double>(n);
  return mean;
}

}  // namespace

Result<Pca> PrincipalComponents(const PointSet& points) {
  const std::size_t n = points.count();
  if (n < 2) return Error{"principal components need at least 2 genomes"};
  const std::uint32_t dims = points.dims;
  Pca pca;
  pca.dims = dims;
  pca.mean = Centroid(points);
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(dims, dims);
  std::vector<double> centred(dims);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t d = 0; d < dims; ++d) centred[d] = points.row(i)[d] - pca.mean[d];
    for (std::uint32_t a = 0; a < dims; ++a) {
      for (std::uint32_t b = 0; b <= a; ++b) covariance(a, b) += centred[a] * centred[b];
    }
  }
  for (std::uint32_t a = 0; a < dims; ++a) {
    for (std::uint32_t b = 0; b <= a; ++b) {
      covariance(a, b) /= static_cast<double>(n - 1);
      covariance(b, a) = covariance(a, b);
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  // Eigen sorts eigenvalues ascending: the leading component is the last column.
  pca.components.resize(std::size_t{dims} * dims);
  pca.variances.resize(dims);
  for (std::uint32_t c = 0; c < dims; ++c) {
    const Eigen::Index column = dims - 1 - c;
    pca.variances[c] = std::max(0.0, solver.eigenvalues()(column));
    std::uint32_t largest = 0;
    for (std::uint32_t d = 1; d < dims; ++d) {
      if (std::abs(solver.eigenvectors()(d, column)) > std::abs(solver.eigenvectors()(largest, column))) {
        largest = d;
      }
    }
    const double sign = solver.eigenvectors()(largest, column) < 0 ? -1.0 : 1.0;
    for (std::uint32_t d = 0; d < dims; ++d) {
      pca.components[std::size_t{c} * dims + d] = sign * solver.eigenvectors()(d, column);
    }
  }
  for (double v : pca.variances) pca.total_variance += v;
  return pca;
}

std::vector<double> Project(const Pca& pca, const double* point, std::uint32_t k) {
  std::vector<double> coordinates(k, 0.0);
  for (std::uint32_t c = 0; c < k && c < pca.dims; ++c) {
    const double* axis = pca.components.data() + std::size_t{c} * pca.dims;
    for (std::uint32_t d = 0; d < pca.dims; ++d) coordinates[c] += (point[d] - pca.mean[d]) * axis[d];
  }
  return coordinates;
}

double MeanDistanceToCentroid(const PointSet& points) {
  const std::size_t n = points.count();
  if (n == 0) return 0.0;
  const std::vector<double> mean = Centroid(points);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += std::sqrt(SquaredDistance(points.row(i), mean.data(), points.dims));
  return sum / static_cast<double>(n);
}

namespace {

std::vector<std::size_t> MaximinSeeds(const PointSet& points, std::uint32_t k) {
  const std::size_t n = points.count();
  const std::vector<double> mean = Centroid(points);
  std::vector<double> nearest(n);
  for (std::size_t i = 0; i < n; ++i) nearest[i] = SquaredDistance(points.row(i), mean.data(), points.dims);
  std::vector<std::size_t> seeds;
  for (std::uint32_t s = 0; s < k; ++s) {
    std::size_t farthest = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (nearest[i] > nearest[farthest]) farthest = i;
    }
    seeds.push_back(farthest);
    for (std::size_t i = 0; i < n; ++i) {
      const double d = SquaredDistance(points.row(i), points.row(farthest), points.dims);
      nearest[i] = s == 0 ? d : std::min(nearest[i], d);
    }
  }
  return seeds;
}

// Renumbers clusters by their lowest point index, so that equal partitions read the same.
void Renumber(Clustering* c, std::uint32_t dims) {
  std::vector<std::uint32_t> order(c->k, c->k);
  std::uint32_t next = 0;
  for (std::uint32_t& label : c->cluster) {
    if (order[label] == c->k) order[label] = next++;
    label = order[label];
  }
  std::vector<double> centres(c->centres.size());
  for (std::uint32_t old = 0; old < c->k; ++old) {
    if (order[old] == c->k) continue;
    std::copy_n(c->centres.begin() + std::size_t{old} * dims, dims,
                centres.begin() + std::size_t{order[old]} * dims);
  }
  centres.resize(std::size_t{next} * dims);
  c->centres = std::move(centres);
  c->k = next;  // a cluster left empty is dropped
}

}  // namespace

Clustering KMeans(const PointSet& points, std::uint32_t k) {
  constexpr int kMaxRounds = 100;
  const std::size_t n = points.count();
  const std::uint32_t dims = points.dims;
  Clustering c;
  c.k = k;
  c.cluster.assign(n, 0);
  for (std::size_t seed : MaximinSeeds(points, k)) {
    c.centres.insert(c.centres.end(), points.row(seed), points.row(seed) + dims);
  }
  for (int round = 0; round < kMaxRounds; ++round) {
    bool changed = round == 0;
    c.within = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t best = 0;
      double best_distance = SquaredDistance(points.row(i), c.centres.data(), dims);
      for (std::uint32_t j = 1; j < k; ++j) {
        const double d = SquaredDistance(points.row(i), c.centres.data() + std::size_t{j} * dims, dims);
        if (d < best_distance) {
          best = j;
          best_distance = d;
        }
      }
      changed = changed || c.cluster[i] != best;
      c.cluster[i] = best;
      c.within += best_distance;
    }
    if (!changed) break;
    std::vector<double> sums(std::size_t{k} * dims, 0.0);
    std::vector<std::size_t> sizes(k, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++sizes[c.cluster[i]];
      for (std::uint32_t d = 0; d < dims; ++d) sums[std::size_t{c.cluster[i]} * dims + d] += points.row(i)[d];
    }
    for (std::uint32_t j = 0; j < k; ++j) {
      if (sizes[j] == 0) continue;  // an empty cluster keeps its centre
      for (std::uint32_t d = 0; d < dims; ++d) {
        c.centres[std::size_t{j} * dims + d] = sums[std::size_t{j} * dims + d] / static_cast<double>(sizes[j]);
      }
    }
  }
  Renumber(&c, dims);
  return c;
}

Clustering ChooseClusters(const PointSet& points, std::uint32_t max_k) {
  const std::uint32_t limit =
      static_cast<std::uint32_t>(std::min<std::size_t>(max_k, points.count()));
  Clustering chosen = KMeans(points, 1);
  for (std::uint32_t k = 2; k <= limit && chosen.within > 0.0; ++k) {
    Clustering more = KMeans(points, k);
    if (!(more.within <= chosen.within / 2)) break;
    chosen = std::move(more);
  }
  return chosen;
}

}  // namespace medea
