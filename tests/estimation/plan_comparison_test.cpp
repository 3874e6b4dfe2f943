// The paper's simulation study (section 7): a SCARA approximated by the
// planar RzRz arm (a1 = 250 mm, a2 = 160 mm) with base offsets, six error
// parameters, position measured with sigma = 0.2 mm. The known plan takes
// all 16 combinations of {0, 30, 60, 90} deg; the proposed one q1, q2 from
// {+90, -90} deg, each value 8 times. The paper reports 1.8-2.4x lower
// estimation errors for the proposed plan.
#include <doctest/doctest.h>

#include <numbers>

#include "estimation/experiment_design.hpp"
#include "estimation/plan_comparison.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

TEST_CASE("section 7: the proposed plan lowers estimation errors 1.8-2.4x") {
  const Model m = parse_model("chain [Tx Ty]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 250 mm\nTx2 = 160 mm\n");
  constexpr double deg = std::numbers::pi / 180;
  const Eigen::MatrixXd known = product_plan({{0, 30 * deg, 60 * deg, 90 * deg}, {0, 30 * deg, 60 * deg, 90 * deg}});
  const Eigen::MatrixXd once = product_plan({{90 * deg, -90 * deg}, {90 * deg, -90 * deg}});
  Eigen::MatrixXd proposed(2, 16);
  for (int k = 0; k < 4; ++k) proposed.middleCols(4 * k, 4) = once;
  PlanComparisonOptions options;
  options.sigma = 0.2e-3;
  options.experiments = 100;
  const PlanComparison c = compare_plans(m, Measurement::Position, known, proposed, options);
  REQUIRE(c.names.size() == 6);
  const Eigen::VectorXd predicted_gain = c.predicted_a.cwiseQuotient(c.predicted_b);
  CHECK(predicted_gain.minCoeff() > 1.8);
  CHECK(predicted_gain.maxCoeff() < 2.45);
  // 100 experiments estimate each RMS error to ~7%; the simulated gains may
  // stray from the predicted ones by a few of those.
  const Eigen::VectorXd simulated_gain = c.rms_a.cwiseQuotient(c.rms_b);
  for (Eigen::Index i = 0; i < simulated_gain.size(); ++i) {
    CAPTURE(c.names[static_cast<std::size_t>(i)]);
    CHECK(simulated_gain[i] == doctest::Approx(predicted_gain[i]).epsilon(0.3));
    CHECK(c.rms_b[i] == doctest::Approx(c.predicted_b[i]).epsilon(0.25));
  }
}
