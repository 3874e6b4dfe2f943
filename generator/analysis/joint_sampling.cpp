#include "analysis/joint_sampling.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/seeded_random.hpp"
#include "error/error.hpp"

namespace kinsynth {

Eigen::MatrixXd sample_configurations(const Model& model, int samples, std::uint64_t seed) {
  for (const Joint& j : model.joints) {
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.upper - j.lower > 1e-9))
      throw InputError(fmt::format(
          "joint {} has limits [{:g}, {:g}] {}: no range to sample, so its motion cannot be told apart "
          "from the fixed geometry",
          j.variable, j.lower, j.upper, j.type == JointType::Revolute ? "rad" : "m"));
  }
  std::mt19937_64 engine(seed);
  const Eigen::Index dof = static_cast<Eigen::Index>(model.dof());
  Eigen::MatrixXd q(dof, samples);
  for (Eigen::Index s = 0; s < samples; ++s) {
    for (Eigen::Index k = 0; k < dof; ++k) {
      const Joint& j = model.joints[static_cast<std::size_t>(k)];
      q(k, s) = draw_uniform(engine, j.lower, j.upper);
    }
  }
  return q;
}

}  // namespace kinsynth
