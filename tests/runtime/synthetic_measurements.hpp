// Measurements simulated from a model at known ("true") parameters, with
// optional white noise on every coordinate.
#pragma once

#include <random>

#include "kinsynth/runtime/kinematics_traits.hpp"

namespace kinsynth::testing {

template <class K>
struct SyntheticExperiment {
  runtime::JointSamples<K> q;
  runtime::MeasurementSamples<K> g;
};

// `count` configurations with joint values uniform in [-lim, lim].
template <class K>
runtime::JointSamples<K> random_configurations(int count, double lim, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-lim, lim);
  runtime::JointSamples<K> q(K::dof, count);
  for (Eigen::Index i = 0; i < q.size(); ++i) q.data()[i] = u(rng);
  return q;
}

template <class K>
runtime::MeasurementSamples<K> simulate(const runtime::JointSamples<K>& q, const runtime::ParameterVector<K>& truth,
                                        double sigma, std::mt19937& rng) {
  runtime::MeasurementSamples<K> g(K::measurement_size, q.cols());
  std::normal_distribution<double> noise(0.0, sigma);
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    K::measure(q.col(i).data(), truth.data(), g.col(i).data(), static_cast<double*>(nullptr));
    if (sigma > 0)
      for (int r = 0; r < K::measurement_size; ++r) g(r, i) += noise(rng);
  }
  return g;
}

template <class K>
runtime::ParameterVector<K> nominal() {
  return Eigen::Map<const runtime::ParameterVector<K>>(K::model_parameters.data());
}

}  // namespace kinsynth::testing
