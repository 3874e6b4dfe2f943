#include "estimation/parameter_correlation.hpp"

#include <algorithm>
#include <cmath>

namespace kinsynth {

Eigen::MatrixXd correlation_matrix(const Eigen::MatrixXd& covariance) {
  const Eigen::VectorXd inverse_sigma = covariance.diagonal().cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd rho = inverse_sigma.asDiagonal() * covariance * inverse_sigma.asDiagonal();
  rho.diagonal().setOnes();  // exactly, not 1 - 2e-16
  return rho;
}

std::vector<CorrelatedPair> strongest_correlations(const Eigen::MatrixXd& correlation, double threshold,
                                                   std::size_t at_least) {
  std::vector<CorrelatedPair> pairs;
  for (Eigen::Index i = 0; i < correlation.rows(); ++i)
    for (Eigen::Index j = i + 1; j < correlation.cols(); ++j) pairs.push_back({i, j, correlation(i, j)});
  std::stable_sort(pairs.begin(), pairs.end(), [](const CorrelatedPair& a, const CorrelatedPair& b) {
    return std::abs(a.correlation) > std::abs(b.correlation);
  });
  std::size_t keep = std::min(at_least, pairs.size());
  while (keep < pairs.size() && std::abs(pairs[keep].correlation) > threshold) ++keep;
  pairs.resize(keep);
  return pairs;
}

}  // namespace kinsynth
