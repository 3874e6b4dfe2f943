// Symbolic derivatives (chain rule through the bound temporaries) equal the
// Jacobians that kinematics/jacobian.cpp builds by differential transforms,
// a different method.
#include <doctest/doctest.h>

#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "support/random_model.hpp"
#include "support/chain_derivative.hpp"
#include "support/numeric_evaluation.hpp"
#include "test_models.hpp"

namespace kinsynth {
namespace {

// Derivatives add one product per chain-rule step to the round-off of the
// frames: still far below 1e-11 for entries of order 1.
constexpr double tolerance = 1e-11;

Eigen::Matrix3d evaluate_rotation(const GiNaC::matrix& frame, const symbolic::NumericValues& values) {
  Eigen::Matrix3d r;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) r(i, j) = values(frame(i, j));
  return r;
}

// Derivative of the tool position and of the end rotation with respect to
// `input`, as a 6-vector: position rows, then vee(dR R^T).
Eigen::Matrix<double, 6, 1> symbolic_column(const symbolic::SymbolicChain& chain, const GiNaC::symbol& input,
                                            symbolic::NumericValues values) {
  const symbolic::ChainDerivative d(chain, input);
  values.add(d.derivatives());
  Eigen::Matrix<double, 6, 1> column;
  for (unsigned i = 0; i < 3; ++i) column[i] = values(d.of(chain.tool_position(i, 0)));
  Eigen::Matrix3d dR;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) dR(i, j) = values(d.of(chain.end_frame(i, j)));
  const Eigen::Matrix3d w = dR * evaluate_rotation(chain.end_frame, values).transpose();
  column.tail<3>() << w(2, 1), w(0, 2), w(1, 0);
  return column;
}

void check_model(const Model& model, std::mt19937& rng) {
  // Every parameter a symbol, so that every column can be differentiated.
  const symbolic::SymbolicChain chain = symbolic::build_symbolic_chain(testing::all_parameters_free(model));
  const Eigen::VectorXd q = testing::random_joint_values(model, rng);
  const Eigen::VectorXd params = testing::random_parameters(model, rng, false);
  const symbolic::NumericValues values(chain, q, params);
  const Eigen::MatrixXd J_pose_params = identification_jacobian(model, q, params, Measurement::Pose);
  const Eigen::MatrixXd J_pose_q = joint_jacobian(model, q, params, Measurement::Pose);
  for (std::size_t i = 0; i < model.parameter_count(); ++i) {
    CAPTURE(model.parameters[i].name);
    const auto column = symbolic_column(chain, *chain.parameters[i], values);
    CHECK((column - J_pose_params.col(static_cast<Eigen::Index>(i))).cwiseAbs().maxCoeff() < tolerance);
  }
  for (std::size_t j = 0; j < model.dof(); ++j) {
    CAPTURE(model.joints[j].variable);
    const auto column = symbolic_column(chain, chain.joints[j], values);
    CHECK((column - J_pose_q.col(static_cast<Eigen::Index>(j))).cwiseAbs().maxCoeff() < tolerance);
  }
}

TEST_CASE("symbolic derivatives of the reference robots equal the analytic Jacobians") {
  std::mt19937 rng(21);
  for (const Model& model : testing::reference_robots()) {
    CAPTURE(model.name);
    check_model(model, rng);
  }
}

TEST_CASE("symbolic derivatives of random models equal the analytic Jacobians") {
  std::mt19937 rng(22);
  for (int m = 0; m < 15; ++m) {
    CAPTURE(m);
    check_model(testing::random_model(rng), rng);
  }
}

}  // namespace
}  // namespace kinsynth
