// Identification of a generated model's parameters from measurements:
// minimise F = sum (phi_i - g(q_i, Pi))^T (phi_i - g(q_i, Pi)) (paper eq. 18)
// by Levenberg-Marquardt or by the iterated linearised step of eq. 19.
#pragma once

#include <algorithm>
#include <cmath>

#include "kinsynth/runtime/identification_options.hpp"
#include "kinsynth/runtime/identification_summary.hpp"
#include "kinsynth/runtime/normal_equations.hpp"
#include "kinsynth/runtime/singular_normal_equations.hpp"

namespace kinsynth::runtime {

namespace detail {

template <GeneratedKinematics K>
const char* identification_input_problem(const Eigen::Ref<const JointSamples<K>>& q,
                                         const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                         const ParameterVector<K>& params) {
  if (q.cols() != g_measured.cols()) return "the joint samples and the measurements differ in number";
  if (q.cols() * K::measurement_size < K::parameter_count)
    return "fewer measured coordinates than parameters";
  if (!q.allFinite() || !g_measured.allFinite()) return "a joint value or a measurement is not finite";
  if (!params.allFinite()) return "a starting parameter value is not finite";
  return nullptr;
}

}  // namespace detail

// Estimates `params` (in: the starting values, usually the nominal ones;
// out: the estimate) from measurements g_measured[:, i] taken at joint
// values q[:, i]. `ws` is reused between calls; nothing is allocated.
template <GeneratedKinematics K>
IdentificationSummary identify_parameters(const Eigen::Ref<const JointSamples<K>>& q,
                                          const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                          ParameterVector<K>& params, IdentificationWorkspace<K>& ws,
                                          const IdentificationOptions& options = {}) {
  IdentificationSummary s;
  s.measurements = static_cast<long>(q.cols());
  if (const char* problem = detail::identification_input_problem<K>(q, g_measured, params)) {
    s.reason = StopReason::InvalidInput;
    s.input_problem = problem;
    return s;
  }
  const bool damped = options.method == Method::LevenbergMarquardt;
  double cost = evaluate_normal_equations<K>(q, g_measured, params, ws, &ws.JtJ, &ws.Jtr);
  s.evaluations = 1;
  s.initial_cost = cost;
  double mu = options.initial_damping;
  double mu_growth = 2.0;
  s.reason = StopReason::MaxIterations;
  while (s.iterations < options.max_iterations) {
    if (ws.Jtr.cwiseAbs().maxCoeff() <= options.gradient_tolerance) {
      s.reason = StopReason::GradientSmall;
      break;
    }
    ++s.iterations;
    ws.damped = ws.JtJ;
    if (damped) {
      // Marquardt's scaling by diag(J^T J) makes the damping independent of
      // the parameters' units; the floor keeps a parameter the measurements
      // do not see (a zero column) from making the system singular.
      const double floor = 1e-12 * std::max(ws.JtJ.diagonal().maxCoeff(), 1e-300);
      ws.damping_scale = ws.JtJ.diagonal().cwiseMax(floor);
      ws.damped.diagonal() += mu * ws.damping_scale;
    }
    ws.solver.compute(ws.damped);
    // The damped system is regular by construction; the undamped one is
    // singular exactly when some parameters are not identifiable.
    if (!damped && is_singular(ws.solver)) {
      s.reason = StopReason::SingularNormalEquations;
      break;
    }
    ws.step = ws.solver.solve(ws.Jtr);
    if (!ws.step.allFinite()) {
      s.reason = damped ? StopReason::NoDescent : StopReason::SingularNormalEquations;
      break;
    }
    if (ws.step.norm() <= options.step_tolerance * (params.norm() + options.step_tolerance)) {
      s.reason = StopReason::StepSmall;
      break;
    }
    ws.trial_parameters = params + ws.step;
    const double trial_cost =
        evaluate_normal_equations<K>(q, g_measured, ws.trial_parameters, ws, &ws.trial_JtJ, &ws.trial_Jtr);
    ++s.evaluations;
    if (trial_cost < cost) {
      // Gain ratio: actual over predicted decrease of the linearised cost,
      // dPi^T (mu D dPi + J^T r); it steers the damping (Nielsen's rule).
      const double predicted = damped ? ws.step.dot(mu * ws.damping_scale.cwiseProduct(ws.step) + ws.Jtr)
                                      : ws.step.dot(ws.Jtr);
      const double rho = predicted > 0 ? (cost - trial_cost) / predicted : 1.0;
      const double decrease = cost - trial_cost;
      params = ws.trial_parameters;
      std::swap(ws.JtJ, ws.trial_JtJ);
      std::swap(ws.Jtr, ws.trial_Jtr);
      const double previous_cost = cost;
      cost = trial_cost;
      mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      mu_growth = 2.0;
      if (decrease <= options.cost_tolerance * previous_cost) {
        s.reason = StopReason::CostStalled;
        break;
      }
    } else if (!damped) {
      s.reason = StopReason::CostIncreased;
      break;
    } else {
      mu *= mu_growth;
      mu_growth *= 2.0;
      if (mu > 1e30) {
        s.reason = StopReason::NoDescent;
        break;
      }
    }
  }
  s.final_cost = cost;
  s.gradient_norm = ws.Jtr.cwiseAbs().maxCoeff();
  const long redundancy = s.measurements * K::measurement_size - K::parameter_count;
  if (redundancy > 0) s.residual_sigma = std::sqrt(cost / static_cast<double>(redundancy));
  return s;
}

}  // namespace kinsynth::runtime
