// Covariance of the estimate of a generated model's parameters under white
// measurement noise of standard deviation sigma per coordinate:
// cov(dPi) = sigma^2 (J_a^T J_a)^-1 (paper eq. 28), J_a evaluated at the
// estimated parameters, by the one covariance computation (covariance.hpp).
#pragma once

#include "kinsynth/runtime/covariance.hpp"
#include "kinsynth/runtime/information_factor.hpp"
#include "kinsynth/runtime/normal_equations.hpp"

namespace kinsynth::runtime {

// Writes the covariance and returns true; returns false (and leaves `cov`
// unspecified) when the rank rule finds J_a rank-deficient and the
// covariance is unbounded. Use IdentificationSummary::residual_sigma for
// sigma when the noise level is not known.
template <GeneratedKinematics K>
bool parameter_covariance(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params, double sigma,
                          IdentificationWorkspace<K>& ws, ParameterMatrix<K>& cov) {
  // J_a^T J_a by blocked rank updates first; J_a row by row only where the
  // normal equations cannot decide (covariance.hpp).
  evaluate_information_matrix<K>(q, params, ws, ws.solver.JtJ);
  RankVerdict verdict;
  if (covariance_from_information<K::parameter_count>(ws.solver.JtJ, static_cast<double>(q.cols() * K::measurement_size),
                                                      sigma, ws.solver.covariance_workspace, cov, verdict))
    return true;
  evaluate_information_factor<K>(q, params, ws, ws.solver.R);
  return covariance_from_factor<K::parameter_count>(ws.solver.R, sigma, ws.solver.covariance_workspace, cov).full();
}

}  // namespace kinsynth::runtime
