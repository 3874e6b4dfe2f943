// The checked-in headers are usable on their own: each compiles (here under
// the project's warnings) and evaluates the same pose and measurement as
// kinsynth's generic numeric kinematics: at nominal parameters that of the
// reference model file, off nominal that of the reduced model it was
// generated for.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "arm7_pose.hpp"
#include "arm7_position.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"
#include "planar2r_pose.hpp"
#include "planar2r_position.hpp"
#include "support/shell_command.hpp"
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

// The model a header was generated for: `kinsynth generate` synthesises the
// reduced model for the measurement, which `kinsynth synthesize` writes as
// a model file with the same default options.
Model synthesized_model(const std::string& robot, const std::string& measure) {
  const std::filesystem::path out =
      std::filesystem::path(KINSYNTH_SCRATCH_DIR) / "synthesized" / (robot + "_" + measure + ".kin");
  std::filesystem::create_directories(out.parent_path());
  const CommandResult run = run_command(shell_quote(KINSYNTH_EXECUTABLE) + " synthesize " +
                                        shell_quote(std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin") +
                                        " --measure " + measure + " > " + shell_quote(out.string()));
  INFO(run.output);
  REQUIRE(run.exit_status == 0);
  return load_model(out);
}

struct Evaluation {
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 3> measured_position{};  // the first three entries of the measurement
};

template <class Kinematics>
Evaluation evaluate(const std::array<double, Kinematics::dof>& q,
                    const std::array<double, Kinematics::parameter_count>& params) {
  Evaluation e;
  Kinematics::forward_kinematics(q.data(), params.data(), e.rotation.data(), e.position.data());
  std::array<double, Kinematics::measurement_size> g{};
  Kinematics::measure(q.data(), params.data(), g.data(), static_cast<double*>(nullptr));
  std::copy(g.begin(), g.begin() + 3, e.measured_position.begin());
  return e;
}

void check_equal(const Evaluation& e, const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params) {
  const Eigen::Isometry3d end = forward_kinematics(model, q, params);
  const Eigen::Vector3d tool = end * model.tool_point_or_origin();
  for (int i = 0; i < 3; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    CHECK(std::abs(e.position[ii] - tool[i]) < tolerance);
    CHECK(std::abs(e.measured_position[ii] - tool[i]) < tolerance);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(e.rotation[3 * ii + static_cast<std::size_t>(c)] - end.linear()(i, c)) < tolerance);
  }
}

template <class Kinematics>
void check_against_generic_kinematics(const std::string& robot, const std::string& measure) {
  const Model written = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin");
  const Model reduced = synthesized_model(robot, measure);
  INFO(robot << " (" << measure << ")");
  REQUIRE(reduced.dof() == static_cast<std::size_t>(Kinematics::dof));
  // The header's parameters are the reduced model's free ones, in order.
  const std::vector<std::size_t> free = reduced.free_parameters();
  REQUIRE(free.size() == static_cast<std::size_t>(Kinematics::parameter_count));
  for (std::size_t k = 0; k < free.size(); ++k)
    CHECK(Kinematics::parameter_names[k] == reduced.parameters[free[k]].name);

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
    INFO("trial " << trial);
    // At nominal, the reduced model is the robot of the model file.
    check_equal(evaluate<Kinematics>(q, Kinematics::model_parameters), written, q_generic,
                written.nominal_parameters());
    // Off nominal, it follows its own parameters.
    std::array<double, Kinematics::parameter_count> params = Kinematics::model_parameters;
    Eigen::VectorXd params_generic = reduced.nominal_parameters();
    for (std::size_t k = 0; k < free.size(); ++k) {
      params[k] += error(rng);
      params_generic[static_cast<Eigen::Index>(free[k])] = params[k];
    }
    check_equal(evaluate<Kinematics>(q, params), reduced, q_generic, params_generic);
  }
}

TEST_CASE("the checked-in headers have the paper's parameter counts") {
  // Pose: N = 6 + 4r + 2p (section 5.1). Position: N_p = 3 + 4r + 2p - 2s
  // (eq. 20), s = 1 when the tool point lies on the last revolute axis
  // (SCARA, PUMA-560, Stanford and arm7 here), 0 for the planar arm, whose
  // tool point is the end of its last link.
  namespace generated = kinsynth::generated;
  CHECK(generated::planar2r_pose::parameter_count == 6 + 4 * 2);       // 14, as in section 4
  CHECK(generated::planar2r_position::parameter_count == 3 + 4 * 2);   // 11
  CHECK(generated::scara_pose::parameter_count == 6 + 4 * 3 + 2 * 1);  // 20
  CHECK(generated::scara_position::parameter_count == 3 + 4 * 3 + 2 * 1 - 2);
  CHECK(generated::puma560_pose::parameter_count == 6 + 4 * 6);        // 30
  CHECK(generated::puma560_position::parameter_count == 25);           // section 5.4, symmetric tool
  CHECK(generated::stanford_pose::parameter_count == 6 + 4 * 5 + 2 * 1);
  CHECK(generated::stanford_position::parameter_count == 3 + 4 * 5 + 2 * 1 - 2);
  CHECK(generated::arm7_pose::parameter_count == 6 + 4 * 7);
  CHECK(generated::arm7_position::parameter_count == 3 + 4 * 7 - 2);
}

TEST_CASE("the checked-in headers agree with the generic kinematics of their models") {
  namespace generated = kinsynth::generated;
  check_against_generic_kinematics<generated::planar2r_position::Kinematics>("planar2r", "position");
  check_against_generic_kinematics<generated::planar2r_pose::Kinematics>("planar2r", "pose");
  check_against_generic_kinematics<generated::scara_position::Kinematics>("scara", "position");
  check_against_generic_kinematics<generated::scara_pose::Kinematics>("scara", "pose");
  check_against_generic_kinematics<generated::puma560_position::Kinematics>("puma560", "position");
  check_against_generic_kinematics<generated::puma560_pose::Kinematics>("puma560", "pose");
  check_against_generic_kinematics<generated::stanford_position::Kinematics>("stanford", "position");
  check_against_generic_kinematics<generated::stanford_pose::Kinematics>("stanford", "pose");
  check_against_generic_kinematics<generated::arm7_position::Kinematics>("arm7", "position");
  check_against_generic_kinematics<generated::arm7_pose::Kinematics>("arm7", "pose");
}

}  // namespace
}  // namespace kinsynth::testing
