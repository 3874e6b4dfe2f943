// The analytic identification and joint Jacobians against central finite
// differences of the forward kinematics.
//
// Step and tolerance: a central difference with step h has truncation error
// h^2/6 |f'''| and rounding error about eps |f| / h. Here |f| and its
// derivatives are of the size of the arm (below 3 m, and below 1 per radian
// for the rotation), so with h = 1e-6 the truncation is ~1e-12 and the
// rounding ~2e-16 * 3 / 1e-6 ~ 1e-9. The tolerance 1e-8 is ten times that,
// far below the size of any real mistake (a wrong column is off by the
// length of a link, 1e-2..1).
//
// Orientation rows: the difference of the rotation is read as the rotation
// vector of R(p + h) R(p - h)^T, divided by 2h, which is the definition of
// the base-frame rows (dR R^T = skew(d_omega)).
#include <doctest/doctest.h>

#include <filesystem>
#include <random>

#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "parse/parser.hpp"
#include "support/random_model.hpp"

namespace kinsynth {
namespace {

constexpr double step = 1e-6;
constexpr double tolerance = 1e-8;

// The column of the measurement's derivative from poses at +h and -h.
Eigen::VectorXd central_difference(const MeasuredPose& plus, const MeasuredPose& minus, Measurement m) {
  Eigen::VectorXd col(measurement_rows(m));
  col.head<3>() = (plus.position - minus.position) / (2 * step);
  if (m == Measurement::Pose) {
    const Eigen::AngleAxisd relative(plus.rotation * minus.rotation.transpose());
    col.tail<3>() = relative.angle() * relative.axis() / (2 * step);
  }
  return col;
}

Eigen::MatrixXd numeric_identification_jacobian(const Model& model, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& params, Measurement m) {
  Eigen::MatrixXd J(measurement_rows(m), params.size());
  for (Eigen::Index k = 0; k < params.size(); ++k) {
    Eigen::VectorXd plus = params, minus = params;
    plus[k] += step;
    minus[k] -= step;
    J.col(k) = central_difference(measured_pose(model, q, plus), measured_pose(model, q, minus), m);
  }
  return J;
}

Eigen::MatrixXd numeric_joint_jacobian(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params,
                                       Measurement m) {
  Eigen::MatrixXd J(measurement_rows(m), q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += step;
    minus[k] -= step;
    J.col(k) = central_difference(measured_pose(model, plus, params), measured_pose(model, minus, params), m);
  }
  return J;
}

void check_jacobians(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params) {
  for (Measurement m : {Measurement::Pose, Measurement::Position}) {
    INFO((m == Measurement::Pose ? "pose" : "position") << " at q = " << q.transpose());
    const Eigen::MatrixXd J_params = identification_jacobian(model, q, params, m);
    REQUIRE(J_params.rows() == measurement_rows(m));
    REQUIRE(J_params.cols() == static_cast<Eigen::Index>(model.parameter_count()));
    const double params_error = (J_params - numeric_identification_jacobian(model, q, params, m)).cwiseAbs().maxCoeff();
    CHECK(params_error < tolerance);

    const Eigen::MatrixXd J_q = joint_jacobian(model, q, params, m);
    REQUIRE(J_q.cols() == static_cast<Eigen::Index>(model.dof()));
    const double q_error = (J_q - numeric_joint_jacobian(model, q, params, m)).cwiseAbs().maxCoeff();
    CHECK(q_error < tolerance);

    // A joint factor contributes q + dq, so the offset's column is the joint's.
    for (std::size_t j = 0; j < model.dof(); ++j)
      CHECK(J_params.col(static_cast<Eigen::Index>(model.joints[j].offset)) == J_q.col(static_cast<Eigen::Index>(j)));
  }
}

void check_model(const Model& model, std::mt19937& rng, int configurations) {
  for (int i = 0; i < configurations; ++i) {
    const Eigen::VectorXd q = testing::random_joint_values(model, rng);
    {
      INFO("nominal parameters");
      check_jacobians(model, q, model.nominal_parameters());
    }
    {
      INFO("perturbed parameters");
      check_jacobians(model, q, testing::perturbed_parameters(model, rng, 0.05));
    }
  }
}

TEST_CASE("Jacobians of every reference robot match central differences") {
  std::mt19937 rng(31);
  for (const auto& entry : std::filesystem::directory_iterator(KINSYNTH_ROBOTS_DIR)) {
    if (entry.path().extension() != ".kin") continue;
    INFO("robot " << entry.path().filename().string());
    check_model(load_model(entry.path()), rng, 10);
  }
}

TEST_CASE("Jacobians of random models match central differences") {
  std::mt19937 rng(32);
  for (int i = 0; i < 200; ++i) {
    INFO("random model #" << i);
    check_model(testing::random_model(rng), rng, 2);
  }
}

TEST_CASE("the position rows are the first three rows of the pose Jacobian") {
  std::mt19937 rng(33);
  const Model model = testing::random_model(rng);
  const Eigen::VectorXd q = testing::random_joint_values(model, rng);
  const Eigen::VectorXd p = testing::perturbed_parameters(model, rng);
  CHECK(identification_jacobian(model, q, p, Measurement::Position) ==
        identification_jacobian(model, q, p, Measurement::Pose).topRows(3));
  CHECK(joint_jacobian(model, q, p, Measurement::Position) == joint_jacobian(model, q, p, Measurement::Pose).topRows(3));
}

TEST_CASE("a reused workspace gives the same Jacobian as a fresh one") {
  std::mt19937 rng(34);
  KinematicsWorkspace ws;
  for (int i = 0; i < 5; ++i) {
    const Model model = testing::random_model(rng);
    const Eigen::VectorXd q = testing::random_joint_values(model, rng);
    const Eigen::VectorXd p = model.nominal_parameters();
    Eigen::MatrixXd J(6, static_cast<Eigen::Index>(model.parameter_count()));
    identification_jacobian(model, q, p, Measurement::Pose, J, ws);
    CHECK(J == identification_jacobian(model, q, p, Measurement::Pose));
  }
}

}  // namespace
}  // namespace kinsynth
