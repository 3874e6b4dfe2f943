// The one Levenberg-Marquardt solver of kinsynth, used by the tool's
// `identify` on the numeric model and by the runtime on generated code.
//
// In the manner of Ceres' TinySolver it is templated on the problem and on
// the parameter count (fixed, or Eigen::Dynamic for sizes known at run
// time), keeps all storage in a workspace sized once, so that iterating
// allocates nothing, and returns a summary with the reason it stopped.
// It sees the measurements only through the normal equations, so how the
// problem evaluates them (one at a time, batched, prepared) is its own
// business. A Problem provides:
//
//   static constexpr int parameters;                  // N, or Eigen::Dynamic
//   Eigen::Index parameter_count() const;
//   long measurement_count() const;
//   Eigen::Index residual_count() const;              // scalar residuals
//   // nullptr when the data are usable; else what is wrong, with the
//   // 0-based measurement in *measurement (or -1).
//   const char* data_problem(long* measurement) const;
//   // Cost F = sum rho(r_i^T r_i) at x (robust_loss.hpp; rho(s) = s for
//   // plain least squares); with JtJ and Jtr non-null also J^T W J and
//   // J^T W r, W = diag(rho'(r_i^T r_i)) per measurement. May return inf
//   // or NaN: the solver rejects such points.
//   double evaluate(const Vector& x, const RobustLoss& loss, Matrix* JtJ, Vector* Jtr);
//   // ... or, better, the same with a fifth argument that receives
//   // sum w_i r_i^T r_i: then the covariance at the estimate comes from the
//   // last accepted normal equations without another pass over the data
//   // (with the squared loss that sum is the cost, and either form does).
//   // The first measurement whose residual at x is not finite, or -1.
//   long first_nonfinite_measurement(const Vector& x);
//   // Upper-triangular R with R^T R = J^T W J at x (the R of a QR of
//   // W^1/2 J); returns sum w_i r_i^T r_i, the weighted squares.
//   double information_factor(const Vector& x, const RobustLoss& loss, Matrix& R);
//   // Brings x to its canonical form (angles into (-pi, pi]); may do nothing.
//   void normalize(Vector& x) const;
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "kinsynth/runtime/identification_options.hpp"
#include "kinsynth/runtime/identification_summary.hpp"
#include "kinsynth/runtime/covariance.hpp"
#include "kinsynth/runtime/scaled_cholesky.hpp"
#include "kinsynth/runtime/singular_normal_equations.hpp"

namespace kinsynth::runtime {

template <int N>
struct SolverWorkspace {
  using Vector = SizedVector<N>;
  using Matrix = SquareMatrix<N>;
  Matrix JtJ, trial_JtJ, damped, R, covariance;
  Vector Jtr, trial_Jtr, step, gauss_newton_step, trial, damping_scale, unit;
  ScaledCholesky<N> solver;
  CovarianceWorkspace<N> covariance_workspace;

  // Sizes everything for n parameters; needed only when N is Dynamic.
  void resize(Eigen::Index n) {
    for (Matrix* m : {&JtJ, &trial_JtJ, &damped, &R, &covariance}) m->resize(n, n);
    for (Vector* v : {&Jtr, &trial_Jtr, &step, &gauss_newton_step, &trial, &damping_scale, &unit}) v->resize(n);
    solver.resize(n);
    covariance_workspace.resize(n);
  }
};

namespace detail {

// max_i |J_i^T r| / (|J_i| |r|): the cosine between the residual and each
// column of J; zero at a stationary point whatever the units.
template <int N>
double gradient_cosine(const Eigen::Matrix<double, N, N>& JtJ, const Eigen::Matrix<double, N, 1>& Jtr, double cost) {
  if (cost == 0.0) return 0.0;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < Jtr.size(); ++i) {
    const double column = std::sqrt(JtJ(i, i));
    if (column > 0.0) worst = std::max(worst, std::abs(Jtr[i]) / (column * std::sqrt(cost)));
  }
  return worst;
}

// The Gauss-Newton step at the current point measured against the
// parameters' standard deviations (and against working precision): the
// largest |step_i| / max(sigma_i, step_tolerance (|x_i| + 1)).
// Infinity when J^T J is singular. With a robust loss the cost F = sum rho
// stands in for the weighted squares in s^2 = F / (n - p): for the concave
// losses rho(s) >= rho'(s) s, and with a few outliers s grows by a small
// factor, which leaves the tolerance a small fraction of sigma.
template <int N>
double gauss_newton_step_over_sigma(SolverWorkspace<N>& ws, const Eigen::Matrix<double, N, 1>& x, double cost,
                                    double redundancy, double step_tolerance) {
  if (!ws.solver.compute(ws.JtJ) || is_singular(ws.solver)) return std::numeric_limits<double>::infinity();
  kernels::copy(ws.Jtr, ws.gauss_newton_step);
  ws.solver.solve_in_place(ws.gauss_newton_step);
  const double s2 = redundancy > 0 ? cost / redundancy : 0.0;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    // Only the diagonal of (J^T J)^-1 is needed: one triangular solve each.
    const double sigma = std::sqrt(std::max(0.0, s2 * ws.solver.inverse_diagonal(i, ws.unit)));
    const double precision = step_tolerance * (std::abs(x[i]) + 1.0);
    worst = std::max(worst, std::abs(ws.gauss_newton_step[i]) / std::max(sigma, precision));
  }
  return std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity();
}

// The problem's cost at x, with the normal equations when JtJ and Jtr are
// given; *weighted_squares receives sum w_i r_i^T r_i, or NaN when the
// problem does not report it and the loss is not the squared one.
template <class Problem, class Vector, class Matrix>
double evaluate(Problem& problem, const Vector& x, const RobustLoss& loss, Matrix* JtJ, Vector* Jtr,
                double* weighted_squares) {
  if constexpr (requires { problem.evaluate(x, loss, JtJ, Jtr, weighted_squares); }) {
    return problem.evaluate(x, loss, JtJ, Jtr, weighted_squares);
  } else {
    const double cost = problem.evaluate(x, loss, JtJ, Jtr);
    *weighted_squares = loss.is_squared() ? cost : std::numeric_limits<double>::quiet_NaN();
    return cost;
  }
}

}  // namespace detail

// Minimises the problem's cost from x (in: the start; out: the estimate).
// The estimate is only ever claimed converged at a finite cost where the
// gradient vanishes or the Gauss-Newton step is negligible, and where the
// rank rule finds J_a of full rank; ws.covariance then holds
// s^2 (J^T W J)^-1 with s = summary.residual_sigma, s^2 = sum w_i r_i^T r_i
// / (n - p): the weighted least-squares covariance at the final weights
// (W = I for plain least squares, paper eq. 28).
template <class Problem>
IdentificationSummary solve_least_squares(Problem& problem, Eigen::Matrix<double, Problem::parameters, 1>& x,
                                          SolverWorkspace<Problem::parameters>& ws,
                                          const IdentificationOptions& options = {}) {
  using Matrix = typename SolverWorkspace<Problem::parameters>::Matrix;
  using Vector = typename SolverWorkspace<Problem::parameters>::Vector;
  IdentificationSummary s;
  s.measurements = problem.measurement_count();
  const Eigen::Index p = problem.parameter_count();
  const double redundancy = static_cast<double>(problem.residual_count() - p);
  if (problem.residual_count() < p) {
    s.reason = StopReason::InvalidInput;
    s.input_problem = "fewer measured coordinates than parameters";
    return s;
  }
  if (const char* problem_text = problem.data_problem(&s.bad_measurement)) {
    s.reason = StopReason::InvalidInput;
    s.input_problem = problem_text;
    return s;
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!std::isfinite(x[i])) {
      s.reason = StopReason::InvalidStart;
      s.bad_parameter = static_cast<long>(i);
      s.input_problem = "the value is not finite";
      return s;
    }
  }
  problem.normalize(x);
  // sum w_i r_i^T r_i at x, as the normal equations ws.JtJ, ws.Jtr are:
  // each accepted step's evaluation becomes the next linearisation point.
  double weighted_squares = 0.0, trial_weighted_squares = 0.0;
  double cost = detail::evaluate(problem, x, options.loss, &ws.JtJ, &ws.Jtr, &weighted_squares);
  s.evaluations = 1;
  s.initial_cost = cost;
  const auto finite_system = [](const Matrix& JtJ, const Vector& Jtr) {
    return kernels::all_finite(JtJ.data(), JtJ.size()) && kernels::all_finite(Jtr.data(), Jtr.size());
  };
  if (!std::isfinite(cost) || !finite_system(ws.JtJ, ws.Jtr)) {
    // Finite data whose residual is not: values so large that their squares
    // overflow (1e308), or a start at which the model is undefined.
    s.reason = StopReason::InvalidInput;
    s.bad_measurement = problem.first_nonfinite_measurement(x);
    s.input_problem = "its residual at the starting parameters is not finite (a value too large, or a unit far off)";
    return s;
  }
  const bool damped = options.method == Method::LevenbergMarquardt;
  double mu = options.initial_damping;
  double mu_growth = 2.0;
  bool stalled = false;
  s.reason = StopReason::MaxIterations;
  for (;;) {
    s.gradient_norm = detail::gradient_cosine(ws.JtJ, ws.Jtr, cost);
    s.step_over_sigma = detail::gauss_newton_step_over_sigma(ws, x, cost, redundancy, options.step_tolerance);
    if (s.gradient_norm <= options.gradient_tolerance) {
      s.reason = StopReason::GradientSmall;
      break;
    }
    if (s.step_over_sigma <= options.step_sigma_tolerance) {
      s.reason = StopReason::StepSmall;
      break;
    }
    if (stalled && s.step_over_sigma <= options.stall_sigma_tolerance) {
      s.reason = StopReason::CostStalled;
      break;
    }
    if (s.iterations >= options.max_iterations) {
      s.reason = StopReason::MaxIterations;
      break;
    }
    ++s.iterations;
    bool solved = true;
    if (damped) {
      // Marquardt's scaling by diag(J^T J) makes the damping independent of
      // the parameters' units; the floor keeps a parameter the measurements
      // do not see (a zero column) from making the system singular.
      double largest = 1e-300;
      for (Eigen::Index i = 0; i < p; ++i) largest = std::max(largest, ws.JtJ(i, i));
      const double floor = 1e-12 * largest;
      kernels::copy(ws.JtJ, ws.damped);
      for (Eigen::Index i = 0; i < p; ++i) {
        ws.damping_scale[i] = std::max(ws.JtJ(i, i), floor);
        ws.damped(i, i) += mu * ws.damping_scale[i];
      }
      // Positive definite in exact arithmetic; a factorisation that fails in
      // rounding (mu underflowing against a rank defect) counts as a
      // rejected step, which raises mu.
      solved = ws.solver.compute(ws.damped);
      if (solved) {
        kernels::copy(ws.Jtr, ws.step);
        ws.solver.solve_in_place(ws.step);
      }
    } else {
      if (!std::isfinite(s.step_over_sigma)) {
        s.reason = StopReason::SingularNormalEquations;
        break;
      }
      kernels::copy(ws.gauss_newton_step, ws.step);
    }
    if (solved && !kernels::all_finite(ws.step.data(), p)) {
      s.reason = damped ? StopReason::NoDescent : StopReason::SingularNormalEquations;
      break;
    }
    double trial_cost = std::numeric_limits<double>::infinity();
    if (solved) {
      for (Eigen::Index i = 0; i < p; ++i) ws.trial[i] = x[i] + ws.step[i];
      problem.normalize(ws.trial);
      trial_cost =
          detail::evaluate(problem, ws.trial, options.loss, &ws.trial_JtJ, &ws.trial_Jtr, &trial_weighted_squares);
      ++s.evaluations;
    }
    const bool finite = solved && std::isfinite(trial_cost) && finite_system(ws.trial_JtJ, ws.trial_Jtr);
    if (finite && trial_cost < cost) {
      // Gain ratio: actual over predicted decrease of the linearised cost,
      // dPi^T (mu D dPi + J^T r); it steers the damping (Nielsen's rule).
      double predicted = 0.0;
      for (Eigen::Index i = 0; i < p; ++i)
        predicted += ws.step[i] * ((damped ? mu * ws.damping_scale[i] * ws.step[i] : 0.0) + ws.Jtr[i]);
      const double rho = predicted > 0 ? (cost - trial_cost) / predicted : 1.0;
      stalled = cost - trial_cost <= options.cost_tolerance * cost;
      // The trial's evaluation becomes the linearisation point (the trial
      // storage is rewritten by the next trial before it is read).
      kernels::copy(ws.trial, x);
      kernels::copy(ws.trial_JtJ, ws.JtJ);
      kernels::copy(ws.trial_Jtr, ws.Jtr);
      cost = trial_cost;
      weighted_squares = trial_weighted_squares;
      mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      mu_growth = 2.0;
    } else if (!damped) {
      s.reason = StopReason::CostIncreased;
      break;
    } else {
      mu *= mu_growth;
      mu_growth *= 2.0;
      if (mu > 1e30) {
        // No step lowers the cost: an optimum to working precision when the
        // Gauss-Newton step is within a fraction of sigma (rounding in a
        // zero-residual fit), otherwise a point that is not stationary.
        s.reason = s.step_over_sigma <= options.stall_sigma_tolerance ? StopReason::CostStalled : StopReason::NoDescent;
        break;
      }
    }
  }
  s.final_cost = cost;
  // The estimate is unique only where J_a has full rank; the same rule as
  // the analysis decides it. A rank-deficient optimum is no convergence.
  // ws.JtJ is J^T W J at x (the last accepted evaluation): where it decides
  // as J_a would (covariance.hpp), no further pass over the data is needed.
  const auto sigma_of = [&](double squares) {
    const double sigma = redundancy > 0 ? std::sqrt(squares / redundancy) : 0.0;
    return std::isfinite(sigma) ? sigma : 0.0;
  };
  if (redundancy > 0) s.residual_sigma = std::sqrt(weighted_squares / redundancy);
  if (!std::isfinite(weighted_squares) ||
      !covariance_from_information<Problem::parameters>(ws.JtJ, static_cast<double>(problem.residual_count()),
                                                        sigma_of(weighted_squares), ws.covariance_workspace,
                                                        ws.covariance, s.rank)) {
    const double squares = problem.information_factor(x, options.loss, ws.R);
    if (redundancy > 0) s.residual_sigma = std::sqrt(squares / redundancy);
    s.rank = covariance_from_factor<Problem::parameters>(ws.R, sigma_of(squares), ws.covariance_workspace,
                                                         ws.covariance);
  }
  if (!s.rank.full() && (s.converged() || s.reason == StopReason::NoDescent)) s.reason = StopReason::NotIdentifiable;
  return s;
}

}  // namespace kinsynth::runtime
