// Correlations of estimated parameters, rho_ij = C_ij / sqrt(C_ii C_jj)
// from their covariance C: near +-1 a pair the measurements barely tell
// apart (the change of one is mostly absorbed by the other).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace kinsynth {

Eigen::MatrixXd correlation_matrix(const Eigen::MatrixXd& covariance);

struct CorrelatedPair {
  Eigen::Index first = 0, second = 0;  // first < second, indices into the covariance
  double correlation = 0;
};

// Every pair with |rho| > threshold, and at least the `at_least` pairs of
// largest |rho|; largest |rho| first.
std::vector<CorrelatedPair> strongest_correlations(const Eigen::MatrixXd& correlation, double threshold = 0.9,
                                                   std::size_t at_least = 5);

}  // namespace kinsynth
