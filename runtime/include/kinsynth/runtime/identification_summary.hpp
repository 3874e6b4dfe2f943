// What an identification did, why it stopped, and, when it did not reach an
// optimum, whether the data or the starting model is at fault.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "kinsynth/runtime/covariance.hpp"

namespace kinsynth::runtime {

enum class StopReason {
  GradientSmall,            // J^T r at rounding level: a stationary point of the cost
  StepSmall,                // the Gauss-Newton step is negligible against the parameters' sigma
  CostStalled,              // the cost stopped falling and the Gauss-Newton step is within a fraction of sigma
  MaxIterations,            // iteration limit reached before convergence
  SingularNormalEquations,  // Gauss-Newton: J^T J cannot be solved (parameters not identifiable)
  CostIncreased,            // Gauss-Newton: the step raised the cost; the previous parameters are kept
  NoDescent,                // Levenberg-Marquardt: no damping found a step that lowers the cost
  NotIdentifiable,          // a stationary point, but J_a is rank-deficient: the estimate is not unique
  InvalidInput,             // sample counts disagree, too few measurements, or non-finite data
  InvalidStart,             // a starting parameter is not finite
};

// Who is to blame when no optimum was reached.
enum class Fault { None, Data, StartingModel, Model };

inline const char* stop_reason_text(StopReason r) {
  switch (r) {
    case StopReason::GradientSmall: return "the gradient J^T r is at rounding level";
    case StopReason::StepSmall: return "the Gauss-Newton step is negligible against the parameters' standard deviations";
    case StopReason::CostStalled: return "the cost stopped decreasing within a fraction of the standard deviations";
    case StopReason::MaxIterations: return "the iteration limit was reached";
    case StopReason::SingularNormalEquations: return "J^T J is singular: some parameters are not identifiable";
    case StopReason::CostIncreased: return "a Gauss-Newton step increased the cost";
    case StopReason::NoDescent: return "no damped step decreases the cost, yet the point is not stationary";
    case StopReason::NotIdentifiable: return "J_a is rank-deficient: some parameters are not identifiable from these measurements";
    case StopReason::InvalidInput: return "invalid data";
    case StopReason::InvalidStart: return "invalid starting parameters";
  }
  return "?";
}

struct IdentificationSummary {
  StopReason reason = StopReason::InvalidInput;
  int iterations = 0;          // accepted or rejected steps
  int evaluations = 0;         // passes over all measurements
  long measurements = 0;
  double initial_cost = NAN;   // F = sum of squared residuals (paper eq. 18)
  double final_cost = NAN;
  // max_i |J_i^T r| / (|J_i| |r|) at the final parameters: 0 at a stationary point.
  double gradient_norm = NAN;
  // max_i |Gauss-Newton step_i| / sigma_i at the final parameters.
  double step_over_sigma = NAN;
  // sqrt(F / (measurements * measurement_size - parameter_count)), the
  // noise level the residuals suggest; NaN without redundant measurements.
  double residual_sigma = NAN;
  RankVerdict rank;            // of J_a at the final parameters (rank_rule.hpp)
  long bad_measurement = -1;   // 0-based measurement whose values or residual are not finite
  long bad_parameter = -1;     // 0-based starting parameter that is not finite
  const char* input_problem = "";  // what is wrong, for InvalidInput / InvalidStart

  bool converged() const {
    return reason == StopReason::GradientSmall || reason == StopReason::StepSmall ||
           reason == StopReason::CostStalled;
  }

  Fault fault() const {
    switch (reason) {
      case StopReason::InvalidInput: return Fault::Data;
      case StopReason::InvalidStart: return Fault::StartingModel;
      case StopReason::NotIdentifiable:
      case StopReason::SingularNormalEquations: return Fault::Model;
      case StopReason::MaxIterations:
      case StopReason::NoDescent:
      case StopReason::CostIncreased: return Fault::StartingModel;
      default: return Fault::None;
    }
  }

  std::string message() const {
    char text[512];
    if (reason == StopReason::InvalidInput || reason == StopReason::InvalidStart) {
      const bool data = reason == StopReason::InvalidInput;
      const long index = data ? bad_measurement : bad_parameter;
      if (index >= 0)
        std::snprintf(text, sizeof text, "identification not run: %s %ld: %s (the %s is at fault)",
                      data ? "measurement" : "starting parameter", index + 1, input_problem,
                      data ? "data" : "starting model");
      else
        std::snprintf(text, sizeof text, "identification not run: %s", input_problem);
      return text;
    }
    std::snprintf(text, sizeof text,
                  "%s after %d iterations (%d evaluations of %ld measurements): %s; cost %.6g -> %.6g, "
                  "gradient cosine %.3g, step/sigma %.3g, residual sigma %.6g",
                  converged() ? "converged" : "stopped", iterations, evaluations, measurements,
                  stop_reason_text(reason), initial_cost, final_cost, gradient_norm, step_over_sigma, residual_sigma);
    std::string out = text;
    if (reason == StopReason::NotIdentifiable || reason == StopReason::SingularNormalEquations) {
      std::snprintf(text, sizeof text,
                    "; rank %d of %d (smallest scaled singular value %.3g of the largest, threshold %.0e%s); the "
                    "model is at fault: reduce it (kinsynth synthesize) or measure more varied configurations",
                    rank.rank, rank.parameters, rank.smallest_singular_value, rank.threshold,
                    rank.zero_columns > 0 ? ", with parameters the measurements do not see" : "");
      out += text;
    } else if (fault() == Fault::StartingModel) {
      out += "; the starting model is too far from the data (or the data do not fit the model): start nearer, "
             "e.g. from identify-axes, or check the data's units";
    }
    return out;
  }
};

}  // namespace kinsynth::runtime
