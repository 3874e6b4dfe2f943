// The checked-in headers are usable on their own: each compiles (here under
// the project's warnings) and evaluates the same pose and measurement as
// kinsynth's generic numeric kinematics of the model file it came from, at
// random joint values and random, non-nominal parameters.
#include <doctest/doctest.h>

#include <array>
#include <random>
#include <string>

#include "arm7_pose.hpp"
#include "arm7_position.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"
#include "planar2r_pose.hpp"
#include "planar2r_position.hpp"
#include "puma560_pose.hpp"
#include "puma560_position.hpp"
#include "scara_pose.hpp"
#include "scara_position.hpp"
#include "stanford_pose.hpp"
#include "stanford_position.hpp"

namespace kinsynth::testing {
namespace {

// 1e-12 (metres, and unitless rotation entries): both sides evaluate the
// same products in double on values of order 1, so they agree to ~1e-15;
// a wrong factor, sign or parameter shows at the size of the 1e-3 errors.
constexpr double tolerance = 1e-12;

template <class Kinematics>
void check_against_generic_kinematics(const std::string& robot) {
  const Model model = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin");
  REQUIRE(model.dof() == static_cast<std::size_t>(Kinematics::dof));
  const std::vector<std::size_t> free = model.free_parameters();
  REQUIRE(free.size() == static_cast<std::size_t>(Kinematics::parameter_count));

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> error(-1e-3, 1e-3);
  for (int trial = 0; trial < 5; ++trial) {
    std::array<double, Kinematics::dof> q{};
    Eigen::VectorXd q_generic(Kinematics::dof);
    for (int j = 0; j < Kinematics::dof; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      q[jj] = std::uniform_real_distribution<double>(Kinematics::joint_lower[jj], Kinematics::joint_upper[jj])(rng);
      q_generic[j] = q[jj];
    }
    std::array<double, Kinematics::parameter_count> params = Kinematics::nominal_parameters;
    Eigen::VectorXd params_generic = model.nominal_parameters();
    for (std::size_t k = 0; k < free.size(); ++k) {
      params[k] += error(rng);
      params_generic[static_cast<Eigen::Index>(free[k])] = params[k];
    }

    std::array<double, 9> rotation{};
    std::array<double, 3> position{};
    Kinematics::forward_kinematics(q.data(), params.data(), rotation.data(), position.data());
    std::array<double, Kinematics::measurement_size> g{};
    Kinematics::measure(q.data(), params.data(), g.data(), static_cast<double*>(nullptr));

    const Eigen::Isometry3d end = forward_kinematics(model, q_generic, params_generic);
    const Eigen::Vector3d tool = end * model.tool_point_or_origin();
    INFO(robot << ", trial " << trial);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(position[static_cast<std::size_t>(i)] - tool[i]) < tolerance);
      // The measurement starts with the tool position, for both types.
      CHECK(std::abs(g[static_cast<std::size_t>(i)] - tool[i]) < tolerance);
      for (int c = 0; c < 3; ++c)
        CHECK(std::abs(rotation[static_cast<std::size_t>(3 * i + c)] - end.linear()(i, c)) < tolerance);
    }
  }
}

TEST_CASE("the checked-in headers agree with the generic kinematics of their models") {
  namespace generated = kinsynth::generated;
  check_against_generic_kinematics<generated::planar2r_position::Kinematics>("planar2r");
  check_against_generic_kinematics<generated::planar2r_pose::Kinematics>("planar2r");
  check_against_generic_kinematics<generated::scara_position::Kinematics>("scara");
  check_against_generic_kinematics<generated::scara_pose::Kinematics>("scara");
  check_against_generic_kinematics<generated::puma560_position::Kinematics>("puma560");
  check_against_generic_kinematics<generated::puma560_pose::Kinematics>("puma560");
  check_against_generic_kinematics<generated::stanford_position::Kinematics>("stanford");
  check_against_generic_kinematics<generated::stanford_pose::Kinematics>("stanford");
  check_against_generic_kinematics<generated::arm7_position::Kinematics>("arm7");
  check_against_generic_kinematics<generated::arm7_pose::Kinematics>("arm7");
}

}  // namespace
}  // namespace kinsynth::testing
