// kinsynth_add_model() inside kinsynth's own build: the planar 2R arm's code
// is generated at build time and its nominal pose is the arm's closed form.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "planar2r.hpp"

namespace kinsynth::testing {
namespace {

namespace arm = kinsynth::generated::planar2r;

// Link lengths of examples/robots/planar2r.kin.
constexpr double link1 = 0.25;
constexpr double link2 = 0.16;

TEST_CASE("the in-tree generated planar 2R code has the arm's sizes") {
  CHECK(arm::dof == 2);
  CHECK(arm::measurement_size == 3);
  CHECK(arm::parameter_names.size() == static_cast<std::size_t>(arm::parameter_count));
  CHECK(arm::joint_is_revolute[0]);
  CHECK(arm::joint_is_revolute[1]);
}

TEST_CASE("the in-tree generated planar 2R code gives the closed-form tool position") {
  // 1e-14 m: a handful of double operations on values below 1 m.
  constexpr double tolerance = 1e-14;
  for (const std::array<double, 2> q : {std::array{0.0, 0.0}, std::array{0.4, -1.3}, std::array{-2.7, 2.2}}) {
    std::array<double, 3> position{};
    std::array<double, 9> rotation{};
    arm::forward_kinematics(q.data(), arm::nominal_parameters.data(), rotation.data(), position.data());
    INFO("q = " << q[0] << ", " << q[1]);
    CHECK(std::abs(position[0] - (link1 * std::cos(q[0]) + link2 * std::cos(q[0] + q[1]))) < tolerance);
    CHECK(std::abs(position[1] - (link1 * std::sin(q[0]) + link2 * std::sin(q[0] + q[1]))) < tolerance);
    CHECK(std::abs(position[2]) < tolerance);
    // The end frame turns by q1 + q2 about z.
    CHECK(std::abs(rotation[0] - std::cos(q[0] + q[1])) < tolerance);
    CHECK(std::abs(rotation[3] - std::sin(q[0] + q[1])) < tolerance);

    std::array<double, 3> measured{};
    arm::measure(q.data(), arm::nominal_parameters.data(), measured.data(), static_cast<double*>(nullptr));
    for (std::size_t i = 0; i < 3; ++i) CHECK(std::abs(measured[i] - position[i]) < tolerance);
  }
}

}  // namespace
}  // namespace kinsynth::testing
