#include "estimation/plan_comparison.hpp"

#include "estimation/least_squares.hpp"
#include "estimation/simulation.hpp"

namespace kinsynth {

PlanComparison compare_plans(const Model& model, Measurement m, const Eigen::MatrixXd& plan_a,
                             const Eigen::MatrixXd& plan_b, const PlanComparisonOptions& options) {
  PlanComparison out;
  const std::vector<std::size_t> free = model.free_parameters();
  for (std::size_t i : free) out.names.push_back(model.parameters[i].name);
  out.predicted_a = parameter_covariance(model, m, plan_a, options.sigma).diagonal().cwiseSqrt();
  out.predicted_b = parameter_covariance(model, m, plan_b, options.sigma).diagonal().cwiseSqrt();

  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::VectorXd sum_a = Eigen::VectorXd::Zero(n), sum_b = Eigen::VectorXd::Zero(n);
  std::mt19937_64 rng(options.seed);
  for (int e = 0; e < options.experiments; ++e) {
    const Eigen::VectorXd truth = perturbed_parameters(model, options.length_error, options.angle_error, rng);
    for (int which = 0; which < 2; ++which) {
      const Eigen::MatrixXd& plan = which == 0 ? plan_a : plan_b;
      const EstimationSummary s = estimate_parameters(model, m, simulate_observations(model, m, plan, truth, options.sigma, rng));
      Eigen::VectorXd& sum = which == 0 ? sum_a : sum_b;
      for (Eigen::Index c = 0; c < n; ++c) {
        const auto p = static_cast<Eigen::Index>(free[static_cast<std::size_t>(c)]);
        sum[c] += (s.parameters[p] - truth[p]) * (s.parameters[p] - truth[p]);
      }
    }
  }
  out.rms_a = (sum_a / options.experiments).cwiseSqrt();
  out.rms_b = (sum_b / options.experiments).cwiseSqrt();
  return out;
}

}  // namespace kinsynth
