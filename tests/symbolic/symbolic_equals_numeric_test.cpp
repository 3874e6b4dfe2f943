// Symbolic kinematics evaluated numerically equals the numeric kinematics.
#include <doctest/doctest.h>

#include "kinematics/forward.hpp"
#include "support/random_model.hpp"
#include "support/numeric_evaluation.hpp"
#include "test_models.hpp"

namespace kinsynth {
namespace {

// Both sides do the same ~100 floating operations per entry on values of
// order 1 m, in different orders: 1e-12 is a thousand times the expected
// round-off and far below any modelling error a wrong term would make.
constexpr double tolerance = 1e-12;

// With `fixed_as_symbols`, the chain of the model with every parameter free,
// so that the fixed ones are symbols too and take random values.
void check_at_random_points(const Model& model, bool fixed_as_symbols, std::mt19937& rng) {
  const symbolic::SymbolicChain chain =
      symbolic::build_symbolic_chain(fixed_as_symbols ? testing::all_parameters_free(model) : model);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = testing::random_joint_values(model, rng);
    const Eigen::VectorXd params = testing::random_parameters(model, rng, !fixed_as_symbols);
    const symbolic::NumericValues values(chain, q, params);
    const Eigen::Isometry3d expected = forward_kinematics(model, q, params);
    const Eigen::Isometry3d actual = symbolic::evaluate_end_frame(chain, values);
    CHECK((actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < tolerance);
    const Eigen::Vector3d tool = expected * model.tool_point_or_origin();
    CHECK((symbolic::evaluate_tool_position(chain, values) - tool).norm() < tolerance);
    // Every intermediate frame as well, not only the end.
    std::vector<Eigen::Isometry3d> frames;
    chain_frames(model, q, params, frames);
    for (std::size_t k = 0; k < frames.size(); ++k)
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 4; ++j)
          CHECK(std::abs(values(chain.frames[k](i, j)) - frames[k].matrix()(i, j)) < tolerance);
  }
}

TEST_CASE("symbolic frames of the reference robots evaluate to the numeric frames") {
  std::mt19937 rng(11);
  for (const Model& model : testing::reference_robots()) {
    CAPTURE(model.name);
    check_at_random_points(model, false, rng);
    check_at_random_points(model, true, rng);
  }
}

TEST_CASE("symbolic frames of random models evaluate to the numeric frames") {
  std::mt19937 rng(12);
  for (int m = 0; m < 40; ++m) {
    const Model model = testing::random_model(rng);
    CAPTURE(m);
    check_at_random_points(model, false, rng);
    check_at_random_points(model, true, rng);
  }
}

TEST_CASE("fixed parameters fold into numbers, free ones stay symbols") {
  const Model model = testing::reference_robots()[2];  // PUMA-560: no parameter is fixed
  const symbolic::SymbolicChain chain = symbolic::build_symbolic_chain(model);
  for (const auto& p : chain.parameters) CHECK(p.has_value());
  Model with_fixed = model;
  with_fixed.parameters[1].fixed = true;
  const symbolic::SymbolicChain folded = symbolic::build_symbolic_chain(with_fixed);
  CHECK_FALSE(folded.parameters[1].has_value());
  CHECK(folded.parameters[0].has_value());
}

}  // namespace
}  // namespace kinsynth
