// The largest difference between two models' end frames at random
// configurations within the first model's joint limits: 0 up to rounding
// when they describe the same kinematics.
#pragma once

#include <algorithm>
#include <random>

#include <doctest/doctest.h>

#include "kinematics/forward.hpp"

namespace kinsynth::testing {

inline double largest_difference(const Model& a, const Model& b, std::mt19937& rng) {
  REQUIRE(a.dof() == b.dof());
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(a.dof()));
    for (std::size_t j = 0; j < a.dof(); ++j)
      q[static_cast<Eigen::Index>(j)] = std::uniform_real_distribution<double>(a.joints[j].lower, a.joints[j].upper)(rng);
    const Eigen::Isometry3d ta = forward_kinematics(a, q, a.nominal_parameters());
    const Eigen::Isometry3d tb = forward_kinematics(b, q, b.nominal_parameters());
    worst = std::max(worst, (ta.matrix() - tb.matrix()).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace kinsynth::testing
