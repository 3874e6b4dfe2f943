// Generated code and the tool compute the rotation vector of a pose
// measurement the same way: a checked-in header's measure() returns, after
// the tool point, the rotation vector of its own end rotation, which must be
// runtime::so3::log of that rotation to the last bit and the rotation vector
// of the closed form. The planar arm with base tilt Rx0 = a and flange tilt
// Rx2 = -a turns by q1 + q2 about Rx(a) e_z, so the angle and the axis of
// the end rotation are known and can be set to the edges of the log: 0,
// 1e-8, just below and at pi, and -pi.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "kinsynth/runtime/so3.hpp"
#include "planar2r_pose.hpp"

namespace kinsynth::testing {
namespace {

namespace arm = kinsynth::generated::planar2r_pose;
constexpr double pi = std::numbers::pi;

TEST_CASE("the generated rotation vector is so3::log at angles 0, 1e-8, near and at pi about tilted axes") {
  REQUIRE(arm::parameter_names[3] == "Rx0");
  REQUIRE(arm::parameter_names[12] == "Rx2");
  for (double tilt : {0.0, 0.3, 1.2, -2.0, pi / 2}) {
    std::array<double, arm::parameter_count> params = arm::nominal_parameters;
    params[3] = tilt;
    params[12] = -tilt;
    const Eigen::Vector3d axis(0.0, -std::sin(tilt), std::cos(tilt));
    for (double angle : {0.0, 1e-8, -1e-8, 1e-5, 0.5, -2.0, 2.1, pi - 1e-6, -(pi - 1e-6), pi - 1e-9, pi, -pi}) {
      INFO("tilt " << tilt << ", angle " << angle);
      const std::array<double, arm::dof> q = {angle, 0.0};
      std::array<double, 9> rotation{};
      std::array<double, 3> position{};
      arm::forward_kinematics(q.data(), params.data(), rotation.data(), position.data());
      std::array<double, arm::measurement_size> g{};
      arm::measure(q.data(), params.data(), g.data(), static_cast<double*>(nullptr));
      const Eigen::Vector3d generated(g[3], g[4], g[5]);

      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data());
      CHECK((generated - runtime::so3::log(R)).cwiseAbs().maxCoeff() <= 1e-15);

      // Rounding of the 1e-16 entries of R moves the angle and the axis by
      // about as much; at pi the sign of w is either.
      const Eigen::Vector3d expected = angle * axis;
      const double error = std::abs(angle) == pi ? std::min((generated - expected).norm(), (generated + expected).norm())
                                                 : (generated - expected).norm();
      CHECK(error < 1e-14);
    }
  }
}

}  // namespace
}  // namespace kinsynth::testing
