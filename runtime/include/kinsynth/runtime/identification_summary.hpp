// What an identification did and why it stopped.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace kinsynth::runtime {

enum class StopReason {
  GradientSmall,        // J^T r vanished: a stationary point of the cost
  StepSmall,            // the last step was below the step tolerance
  CostStalled,          // the last accepted step barely lowered the cost
  MaxIterations,        // iteration limit reached before convergence
  SingularNormalEquations,  // Gauss-Newton: J^T J cannot be solved (parameters not identifiable)
  CostIncreased,        // Gauss-Newton: the step raised the cost; the previous parameters are kept
  NoDescent,            // Levenberg-Marquardt: no damping found a step that lowers the cost
  InvalidInput,         // sample counts disagree, too few measurements, or non-finite values
};

inline const char* stop_reason_text(StopReason r) {
  switch (r) {
    case StopReason::GradientSmall: return "the gradient J^T r vanished";
    case StopReason::StepSmall: return "the step fell below the step tolerance";
    case StopReason::CostStalled: return "the cost stopped decreasing";
    case StopReason::MaxIterations: return "the iteration limit was reached";
    case StopReason::SingularNormalEquations: return "J^T J is singular: some parameters are not identifiable";
    case StopReason::CostIncreased: return "a Gauss-Newton step increased the cost";
    case StopReason::NoDescent: return "no damped step decreases the cost";
    case StopReason::InvalidInput: return "invalid input";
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
  double gradient_norm = NAN;  // max |J^T r| at the final parameters
  // sqrt(F / (measurements * measurement_size - parameter_count)), the
  // noise level the residuals suggest; NaN without redundant measurements.
  double residual_sigma = NAN;
  const char* input_problem = "";  // what is wrong, for InvalidInput

  bool converged() const {
    return reason == StopReason::GradientSmall || reason == StopReason::StepSmall ||
           reason == StopReason::CostStalled;
  }

  std::string message() const {
    if (reason == StopReason::InvalidInput) return std::string("identification not run: ") + input_problem;
    char text[320];
    std::snprintf(text, sizeof text,
                  "%s after %d iterations (%d evaluations of %ld measurements): %s; cost %.6g -> %.6g, "
                  "max |J^T r| %.3g, residual sigma %.6g",
                  converged() ? "converged" : "stopped", iterations, evaluations, measurements,
                  stop_reason_text(reason), initial_cost, final_cost, gradient_norm, residual_sigma);
    return text;
  }
};

}  // namespace kinsynth::runtime
