// Identification of a generated model's parameters from measurements:
// minimise F = sum (phi_i - g(q_i, Pi))^T (phi_i - g(q_i, Pi)) (paper eq. 18)
// with the one solver (levenberg_marquardt.hpp), by Levenberg-Marquardt or
// by the iterated linearised step of eq. 19.
#pragma once

#include <algorithm>
#include <cmath>

#include "kinsynth/runtime/identification_options.hpp"
#include "kinsynth/runtime/identification_summary.hpp"
#include "kinsynth/runtime/information_factor.hpp"
#include "kinsynth/runtime/levenberg_marquardt.hpp"
#include "kinsynth/runtime/measurement_batch.hpp"
#include "kinsynth/runtime/normal_equations.hpp"

namespace kinsynth::runtime {

// The solver's view of measurements of a generated model.
template <GeneratedKinematics K>
class GeneratedModelProblem {
 public:
  static constexpr int parameters = K::parameter_count;
  using Vector = ParameterVector<K>;
  using Matrix = ParameterMatrix<K>;

  GeneratedModelProblem(const Eigen::Ref<const JointSamples<K>>& q,
                        const Eigen::Ref<const MeasurementSamples<K>>& g_measured, IdentificationWorkspace<K>& ws)
      : q_(q), g_(g_measured), ws_(ws) {}

  Eigen::Index parameter_count() const { return K::parameter_count; }
  long measurement_count() const { return static_cast<long>(q_.cols()); }
  Eigen::Index residual_count() const { return q_.cols() * K::measurement_size; }

  const char* data_problem(long* measurement) const {
    *measurement = -1;
    if (q_.cols() != g_.cols()) return "the joint samples and the measurements differ in number";
    const auto finite = [](const double* v, int n) {
      for (int k = 0; k < n; ++k)
        if (!std::isfinite(v[k])) return false;
      return true;
    };
    for (Eigen::Index i = 0; i < q_.cols(); ++i) {
      if (!finite(q_.data() + i * q_.outerStride(), K::dof) ||
          !finite(g_.data() + i * g_.outerStride(), K::measurement_size)) {
        *measurement = static_cast<long>(i);
        return "a joint value or a measured coordinate is not finite";
      }
    }
    return nullptr;
  }

  double evaluate(const Vector& x, const RobustLoss& loss, Matrix* JtJ, Vector* Jtr, double* weighted_squares) {
    return evaluate_normal_equations<K>(q_, g_, x, loss, ws_, JtJ, Jtr, weighted_squares);
  }

  long first_nonfinite_measurement(const Vector& x) {
    const auto prepared = PreparedParameters<K>::make(x.data());
    for (Eigen::Index start = 0; start < q_.cols(); start += ws_.batch) {
      const int count = static_cast<int>(std::min<Eigen::Index>(ws_.batch, q_.cols() - start));
      detail::measure_batch_of<K>(q_, start, count, prepared, ws_, true);
      detail::batch_residuals<K>(g_, start, count, ws_);
      for (int k = 0; k < count; ++k) {
        if (!std::isfinite(ws_.residual_squares(k, 0))) return static_cast<long>(start + k);
      }
    }
    return -1;
  }

  double information_factor(const Vector& x, const RobustLoss& loss, Matrix& R) {
    return evaluate_information_factor<K>(q_, g_, x, loss, ws_, R);
  }
  void normalize(Vector&) const {}

 private:
  Eigen::Ref<const JointSamples<K>> q_;
  Eigen::Ref<const MeasurementSamples<K>> g_;
  IdentificationWorkspace<K>& ws_;
};

// Estimates `params` (in: the starting values, usually the nominal ones;
// out: the estimate) from measurements g_measured[:, i] taken at joint
// values q[:, i]. `ws` is reused between calls; nothing is allocated.
// On convergence ws.solver.covariance holds the covariance at the estimate
// for the noise level summary.residual_sigma.
template <GeneratedKinematics K>
IdentificationSummary identify_parameters(const Eigen::Ref<const JointSamples<K>>& q,
                                          const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                          ParameterVector<K>& params, IdentificationWorkspace<K>& ws,
                                          const IdentificationOptions& options = {}) {
  GeneratedModelProblem<K> problem(q, g_measured, ws);
  if (q.cols() != g_measured.cols()) {
    IdentificationSummary s;
    s.measurements = static_cast<long>(q.cols());
    s.reason = StopReason::InvalidInput;
    s.input_problem = "the joint samples and the measurements differ in number";
    return s;
  }
  ParameterVector<K> x;
  kernels::copy(params, x);
  const IdentificationSummary s = solve_least_squares(problem, x, ws.solver, options);
  if (s.reason != StopReason::InvalidInput && s.reason != StopReason::InvalidStart) kernels::copy(x, params);
  return s;
}

}  // namespace kinsynth::runtime
