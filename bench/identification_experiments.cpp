#include "identification_experiments.hpp"

#include <numbers>
#include <random>
#include <stdexcept>

#include "kinsynth/runtime/measuring_frame.hpp"

namespace kinsynth::bench {
namespace {

// Position noise of a laser tracker, so that the fits have a real residual.
constexpr double noise = 50e-6;

// Random configurations inside the joint limits, measurements of the true
// model with noise.
template <class K>
void simulate(IdentificationExperiment<K>& x, std::mt19937& rng) {
  x.q.resize(K::dof, identification_measurements);
  for (int i = 0; i < identification_measurements; ++i)
    for (int j = 0; j < K::dof; ++j)
      x.q(j, i) = std::uniform_real_distribution<double>(K::joint_lower[static_cast<std::size_t>(j)],
                                                         K::joint_upper[static_cast<std::size_t>(j)])(rng);
  x.g.resize(K::measurement_size, identification_measurements);
  std::normal_distribution<double> error(0.0, noise);
  for (int i = 0; i < identification_measurements; ++i) {
    K::measure(x.q.col(i).data(), x.truth.data(), x.g.col(i).data(), static_cast<double*>(nullptr));
    for (int r = 0; r < K::measurement_size; ++r) x.g(r, i) += error(rng);
  }
}

// Geometric errors of a built arm: up to a millimetre or a milliradian.
template <class K>
Eigen::Matrix<double, K::parameter_count, 1> perturbed_nominal(int robot_parameters, std::mt19937& rng) {
  Eigen::Matrix<double, K::parameter_count, 1> p =
      Eigen::Map<const Eigen::Matrix<double, K::parameter_count, 1>>(K::model_parameters.data());
  std::uniform_real_distribution<double> error(-1e-3, 1e-3);
  for (int i = 0; i < robot_parameters; ++i) p[i] += error(rng);
  return p;
}

}  // namespace

const IdentificationExperiment<PumaKinematics>& puma_experiment() {
  static const IdentificationExperiment<PumaKinematics> e = [] {
    using K = PumaKinematics;
    IdentificationExperiment<K> x;
    std::mt19937 rng(2024);
    x.start = Eigen::Map<const Eigen::Matrix<double, K::parameter_count, 1>>(K::model_parameters.data());
    x.truth = perturbed_nominal<K>(K::parameter_count, rng);
    simulate(x, rng);
    return x;
  }();
  return e;
}

const IdentificationExperiment<Ur5RelativeKinematics>& ur5_relative_experiment() {
  static const IdentificationExperiment<Ur5RelativeKinematics> e = [] {
    using K = Ur5RelativeKinematics;
    constexpr int robot_parameters = K::parameter_count - 6;
    IdentificationExperiment<K> x;
    std::mt19937 rng(2025);
    x.truth = perturbed_nominal<K>(robot_parameters, rng);
    // The tracker 2.4 m away, turned 145 degrees about its vertical and
    // tilted a little: a placement no nominal guess is near.
    constexpr double deg = std::numbers::pi / 180;
    const double placement[6] = {1.9, -1.3, 0.45, 4 * deg, -7 * deg, 145 * deg};
    for (int k = 0; k < 6; ++k) x.truth[robot_parameters + k] = placement[k];
    simulate(x, rng);
    // The start: the nominal robot, the placement registered onto the data
    // in closed form by the runtime (the start `kinsynth identify` takes).
    x.start = Eigen::Map<const Eigen::Matrix<double, K::parameter_count, 1>>(K::model_parameters.data());
    const runtime::MeasuringFrameRegistration registration = runtime::register_measuring_frame<K>(x.q, x.g, x.start);
    if (registration.problem) throw std::runtime_error(registration.problem);
    return x;
  }();
  return e;
}

}  // namespace kinsynth::bench
