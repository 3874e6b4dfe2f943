// A 6-DOF arm with a full six-parameter block around every joint (48 error
// parameters, more than any calibration model needs) stays small in the
// bound form: short definitions, and short derivatives of them. How long
// generation takes is the benchmarks' business, not a test's.
#include <doctest/doctest.h>

#include "kinematics/forward.hpp"
#include "parse/parser.hpp"
#include "support/random_model.hpp"
#include "support/chain_derivative.hpp"
#include "support/numeric_evaluation.hpp"
#include "test_models.hpp"

namespace kinsynth {
namespace {

const char* const complete_puma = R"(robot puma_complete
chain [Tx Ty Tz Rx Ry Rz]_0 Rz(q1) [Tx Ty Tz Rx Ry Rz]_1 Rz(q2) [Tx Ty Tz Rx Ry Rz]_2 Rz(q3) [Tx Ty Tz Rx Ry Rz]_3 Rz(q4) [Tx Ty Tz Rx Ry Rz]_4 Rz(q5) [Tx Ty Tz Rx Ry Rz]_5 Rz(q6) [Tx Ty Tz Rx Ry Rz]_6
Rx1 = 90deg
Tx2 = 0.4318
Tz3 = 0.15005
Tx3 = 0.0203
Rx3 = -90deg
Tz4 = 0.4318
Rx4 = 90deg
Rx5 = -90deg
tool 0 0 0.1
)";

std::size_t tree_size(const GiNaC::ex& e) {
  std::size_t n = 1;
  for (std::size_t i = 0; i < e.nops(); ++i) n += tree_size(e.op(i));
  return n;
}

TEST_CASE("a 48-parameter 6-DOF model stays tractable") {
  const Model model = parse_model(complete_puma, "complete_puma");
  REQUIRE(model.parameter_count() == 48);
  const symbolic::SymbolicChain chain = symbolic::build_symbolic_chain(model);
  std::size_t largest = 0;
  for (const auto& d : chain.definitions.definitions()) largest = std::max(largest, tree_size(d.value));
  // A frame entry after a rotation is a*c + b*s: a handful of nodes. Any
  // expansion of the product would make single entries thousands of nodes.
  CHECK(largest <= 12);
  // 54 factors x 12 entries bound at most once each, plus the trig pairs.
  CHECK(chain.definitions.definitions().size() <= 54 * 12 + 2 * 48);

  std::size_t derivative_definitions = 0;
  std::mt19937 rng(31);
  const Eigen::VectorXd q = testing::random_joint_values(model, rng);
  const Eigen::VectorXd params = testing::random_parameters(model, rng, false);
  symbolic::NumericValues values(chain, q, params);
  for (const auto& p : chain.parameters) {
    const symbolic::ChainDerivative d(chain, *p);
    derivative_definitions += d.derivatives().definitions().size();
    for (const auto& def : d.derivatives().definitions()) largest = std::max(largest, tree_size(def.value));
  }
  MESSAGE("48-parameter chain: ", chain.definitions.definitions().size(), " definitions, ", derivative_definitions,
          " derivative definitions, largest ", largest, " nodes");
  // Each derivative definition is the chain rule over one short definition.
  CHECK(largest <= 40);
  const Eigen::Isometry3d expected = forward_kinematics(model, q, params);
  CHECK((symbolic::evaluate_end_frame(chain, values).matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-12);
}

}  // namespace
}  // namespace kinsynth
