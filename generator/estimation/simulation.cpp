#include "estimation/simulation.hpp"

#include "analysis/seeded_random.hpp"
#include "kinsynth/runtime/so3.hpp"

namespace kinsynth {

Observations noise_free_observations(const Model& model, Measurement m, const Eigen::MatrixXd& plan,
                                     const Eigen::VectorXd& params) {
  Observations obs;
  obs.configurations = plan;
  obs.measured.resize(measurement_rows(m), plan.cols());
  for (Eigen::Index i = 0; i < plan.cols(); ++i) {
    const MeasuredPose pose = measured_pose(model, plan.col(i), params);
    obs.measured.col(i).head<3>() = pose.position;
    if (m == Measurement::Pose) obs.measured.col(i).tail<3>() = runtime::so3::log(pose.rotation);
  }
  return obs;
}

void add_measurement_noise(Observations& obs, Measurement m, const MeasurementNoise& noise, std::mt19937_64& rng) {
  for (Eigen::Index i = 0; i < obs.measured.cols(); ++i) {
    obs.measured.col(i).head<3>() += noise.position * draw_normal_vector(rng);
    if (m == Measurement::Pose) {
      const Eigen::Vector3d dw = noise.orientation * draw_normal_vector(rng);
      obs.measured.col(i).tail<3>() =
          runtime::so3::log(runtime::so3::exp(dw) * runtime::so3::exp(obs.measured.col(i).tail<3>()));
    }
  }
}

Observations simulate_observations(const Model& model, Measurement m, const Eigen::MatrixXd& plan,
                                   const Eigen::VectorXd& params, const MeasurementNoise& noise, std::mt19937_64& rng) {
  Observations obs = noise_free_observations(model, m, plan, params);
  add_measurement_noise(obs, m, noise, rng);
  return obs;
}

Observations simulate_observations(const Model& model, Measurement m, const Eigen::MatrixXd& plan,
                                   const Eigen::VectorXd& params, double sigma, std::mt19937_64& rng) {
  return simulate_observations(model, m, plan, params, MeasurementNoise{sigma, sigma}, rng);
}

Eigen::VectorXd perturbed_parameters(const Model& model, double length_error, double angle_error, std::mt19937_64& rng) {
  Eigen::VectorXd p = model.nominal_parameters();
  for (std::size_t i : model.free_parameters()) {
    const bool length = model.parameters[i].motion.motion == Motion::Translation;
    p[static_cast<Eigen::Index>(i)] += draw_normal(rng) * (length ? length_error : angle_error);
  }
  return p;
}

Eigen::MatrixXd random_configurations(const Model& model, int count, std::mt19937_64& rng) {
  Eigen::MatrixXd plan(static_cast<Eigen::Index>(model.dof()), count);
  for (Eigen::Index c = 0; c < count; ++c)
    for (std::size_t j = 0; j < model.dof(); ++j)
      plan(static_cast<Eigen::Index>(j), c) = draw_uniform(rng, model.joints[j].lower, model.joints[j].upper);
  return plan;
}

}  // namespace kinsynth
