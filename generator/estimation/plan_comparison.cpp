#include "estimation/plan_comparison.hpp"

#include <random>

#include <Eigen/Geometry>

#include "estimation/least_squares.hpp"

namespace kinsynth {
namespace {

Observations simulate(const Model& model, Measurement m, const Eigen::MatrixXd& plan, const Eigen::VectorXd& truth,
                      double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  Observations obs;
  obs.configurations = plan;
  obs.measured.resize(measurement_rows(m), plan.cols());
  for (Eigen::Index i = 0; i < plan.cols(); ++i) {
    const MeasuredPose pose = measured_pose(model, plan.col(i), truth);
    obs.measured.col(i).head<3>() = pose.position + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (m == Measurement::Pose) {
      const Eigen::Vector3d dw(noise(rng), noise(rng), noise(rng));
      const Eigen::AngleAxisd rotation(Eigen::AngleAxisd(dw.norm(), dw.normalized()).toRotationMatrix() *
                                       pose.rotation);
      obs.measured.col(i).tail<3>() = rotation.angle() * rotation.axis();
    }
  }
  return obs;
}

}  // namespace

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
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int e = 0; e < options.experiments; ++e) {
    Eigen::VectorXd truth = model.nominal_parameters();
    for (std::size_t i : free) {
      const bool length = model.parameters[i].motion.motion == Motion::Translation;
      truth[static_cast<Eigen::Index>(i)] += unit(rng) * (length ? options.length_error : options.angle_error);
    }
    for (int which = 0; which < 2; ++which) {
      const Eigen::MatrixXd& plan = which == 0 ? plan_a : plan_b;
      const EstimationSummary s = estimate_parameters(model, m, simulate(model, m, plan, truth, options.sigma, rng));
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
