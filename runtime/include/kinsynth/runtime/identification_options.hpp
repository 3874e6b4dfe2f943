// How an identification iterates and when it stops.
#pragma once

namespace kinsynth::runtime {

enum class Method {
  // Damped steps (J^T J + mu D) dPi = J^T r, D = diag(J^T J): converges from
  // further away and through rank-deficient normal equations.
  LevenbergMarquardt,
  // The paper's linearised step dPi = (J^T J)^-1 J^T r (eq. 19), iterated;
  // stops when the normal equations are singular or the cost grows.
  GaussNewton,
};

struct IdentificationOptions {
  Method method = Method::LevenbergMarquardt;
  int max_iterations = 100;
  // Converged when the largest entry of J^T r is at most this (the cost is
  // stationary), ...
  double gradient_tolerance = 1e-20;
  // ... or the step is at most step_tolerance * (|Pi| + step_tolerance) ...
  double step_tolerance = 1e-12;
  // ... or an accepted step lowers the cost by at most this fraction: with
  // noisy data that point is reached within a few Gauss-Newton steps, and a
  // further 1e-10 of the cost is far below what the noise can resolve.
  // Noise-free data are unaffected: their cost keeps falling by orders of
  // magnitude until the step criterion stops them.
  double cost_tolerance = 1e-10;
  // Starting damping mu, relative to diag(J^T J).
  double initial_damping = 1e-4;
};

}  // namespace kinsynth::runtime
