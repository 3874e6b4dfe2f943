// The uncertainty of an estimate (paper 6.2) and the radius of eq. (25).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "estimation/axis_radius.hpp"
#include "error/error.hpp"
#include "error/internal_error.hpp"
#include "estimation/estimate_uncertainty.hpp"
#include "estimation/experiment_design.hpp"
#include "estimation/least_squares.hpp"
#include "estimation/simulation.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

Model planar_with_base() {
  return parse_model("chain [Tx Ty]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 250 mm\nTx2 = 160 mm\n");
}

}  // namespace

TEST_CASE("the residual's noise level recovers the simulated noise") {
  // 3 x 3 x 40 = 360 measured coordinates, 5 estimated parameters: the
  // unbiased estimate of sigma has a relative spread of about
  // 1/sqrt(2 * 355) = 4%, so 15% is more than three spreads.
  const Model m = planar_with_base();
  std::vector<double> q1, q2;
  for (int i = 0; i < 12; ++i) q1.push_back(-1.5 + 0.25 * i);
  for (int i = 0; i < 10; ++i) q2.push_back(-2.0 + 0.4 * i);
  const Eigen::MatrixXd plan = product_plan({q1, q2});
  const double sigma = 2e-4;
  std::mt19937_64 rng(11);
  const Observations obs = simulate_observations(m, Measurement::Position, plan, m.nominal_parameters(), sigma, rng);
  const EstimationSummary s = estimate_parameters(m, Measurement::Position, obs);
  REQUIRE(s.converged);
  const EstimateUncertainty u = estimate_uncertainty(m, Measurement::Position, obs, s);
  CHECK(u.sigma == doctest::Approx(sigma).epsilon(0.15));
  // The covariance is that of eq. (28) at the estimate with this sigma.
  const Eigen::MatrixXd expected = parameter_covariance(calibrated_model(m, s), Measurement::Position, plan, u.sigma);
  CHECK((u.covariance - expected).norm() <= 1e-12 * expected.norm());
}

TEST_CASE("the calibrated model carries the estimate as nominal values") {
  const Model m = planar_with_base();
  EstimationSummary s;
  s.parameters = m.nominal_parameters() + Eigen::VectorXd::Constant(m.parameter_count(), 1e-3);
  const Model c = calibrated_model(m, s);
  CHECK((c.nominal_parameters() - s.parameters).norm() == 0.0);
  CHECK(c.parameters.size() == m.parameters.size());
}

TEST_CASE("no uncertainty from as many values as parameters") {
  const Model m = planar_with_base();
  const Eigen::MatrixXd plan = product_plan({{0.0}, {0.5}});
  std::mt19937_64 rng(1);
  const Observations obs = simulate_observations(m, Measurement::Position, plan, m.nominal_parameters(), 0.0, rng);
  EstimationSummary s;
  s.parameters = m.nominal_parameters();
  s.estimated = m.free_parameters();
  CHECK_THROWS_WITH_AS(estimate_uncertainty(m, Measurement::Position, obs, s), doctest::Contains("cannot determine"),
                       kinsynth::InputError);
}

TEST_CASE("the radius of eq. (25) is the tool point's distance from the axis") {
  // Planar 2R with links a1, a2 and a height along z that leaves the radii
  // unchanged: about axis 2 the radius is a2, about axis 1 it is the
  // distance of the tool point from the origin in the plane.
  const Model m = parse_model("chain Rz(q1) [Tx]_1 Rz(q2) [Tx Tz]_2\nTx1 = 0.3\nTx2 = 0.2\nTz2 = 0.7\n");
  Eigen::VectorXd q(2);
  q << 0.4, 1.1;
  CHECK(tool_point_axis_radius(m, 1, q) == doctest::Approx(0.2).epsilon(1e-12));
  CHECK(tool_point_axis_radius(m, 0, q) ==
        doctest::Approx(std::sqrt(0.3 * 0.3 + 0.2 * 0.2 + 2 * 0.3 * 0.2 * std::cos(1.1))).epsilon(1e-12));
  CHECK_THROWS_AS(tool_point_axis_radius(m, 2, q), kinsynth::InternalError);
}
