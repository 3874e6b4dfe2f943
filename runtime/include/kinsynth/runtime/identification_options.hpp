// How an identification iterates and when it stops.
#pragma once

#include "kinsynth/runtime/robust_loss.hpp"

namespace kinsynth::runtime {

enum class Method {
  // Damped steps (J^T J + mu D) dPi = J^T r, D = diag(J^T J): converges from
  // further away and through rank-deficient normal equations.
  LevenbergMarquardt,
  // The paper's linearised step dPi = (J^T J)^-1 J^T r (eq. 19), iterated;
  // stops when the normal equations are singular or the cost grows.
  GaussNewton,
};

// The stop rule recognises an optimum in three ways; each is checked with
// the undamped (Gauss-Newton) step at the current parameters, so a heavily
// damped short step far from the optimum never counts as convergence.
struct IdentificationOptions {
  Method method = Method::LevenbergMarquardt;
  int max_iterations = 100;
  // Gradient at rounding level: every column of J is orthogonal to the
  // residual, |J_i^T r| <= gradient_tolerance |J_i| |r|. Rounding leaves a
  // cosine of about 1e-16 sqrt(rows); 1e-10 is far above that and far below
  // anything a step could still improve.
  double gradient_tolerance = 1e-10;
  // The Gauss-Newton step is below step_sigma_tolerance x the parameter's
  // standard deviation sigma_i = s sqrt((J^T J)^-1_ii), s^2 = F / (n - p):
  // the remaining change is statistically nothing (a fit at the noise floor).
  double step_sigma_tolerance = 1e-3;
  // ... or below step_tolerance x (|Pi_i| + 1) (SI units: 1e-12 m or rad at
  // least): working precision, for noise-free data whose sigma_i is itself
  // at rounding level.
  double step_tolerance = 1e-12;
  // An accepted step lowered the cost by at most this fraction and the
  // Gauss-Newton step is within stall_sigma_tolerance x sigma_i.
  double cost_tolerance = 1e-12;
  double stall_sigma_tolerance = 0.1;
  // Starting damping mu, relative to diag(J^T J).
  double initial_damping = 1e-4;
  // The cost of one measurement as a function of its squared residual norm
  // (robust_loss.hpp); squared is plain least squares.
  RobustLoss loss;
};

}  // namespace kinsynth::runtime
