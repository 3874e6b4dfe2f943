// Covariance of the estimate under white measurement noise of standard
// deviation sigma per coordinate: cov(dPi) = sigma^2 (J_a^T J_a)^-1
// (paper eq. 28), J_a evaluated at the estimated parameters.
#pragma once

#include "kinsynth/runtime/normal_equations.hpp"
#include "kinsynth/runtime/singular_normal_equations.hpp"

namespace kinsynth::runtime {

// Writes the covariance and returns true; returns false (and leaves `cov`
// unspecified) when J_a^T J_a is singular (singular_normal_equations.hpp)
// and the covariance is unbounded. Use IdentificationSummary::residual_sigma for
// sigma when the noise level is not known.
template <GeneratedKinematics K>
bool parameter_covariance(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params, double sigma,
                          IdentificationWorkspace<K>& ws, ParameterMatrix<K>& cov) {
  evaluate_information_matrix<K>(q, params, ws, ws.JtJ);
  ws.solver.compute(ws.JtJ);
  if (is_singular(ws.solver)) return false;
  cov.setIdentity();
  ws.solver.solveInPlace(cov);
  cov *= sigma * sigma;
  return true;
}

}  // namespace kinsynth::runtime
