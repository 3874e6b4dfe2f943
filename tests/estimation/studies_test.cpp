// The paper's studies at reduced size: the closed forms of 6.1, agreement of
// simulation with prediction, section 7's gains, and the constant offset
// taken up by the base alone.
#include <doctest/doctest.h>

#include <cmath>

#include "estimation/studies.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

TEST_CASE("fig1 at reduced size: proposed below known, prismatic gain in closed form, simulation near prediction") {
  AxisStudyOptions o;
  o.first = 5;
  o.last = 9;
  o.runs = 60;
  const std::vector<AxisStudyRow> rows = axis_plan_study(o);
  REQUIRE(rows.size() == 5);
  for (const AxisStudyRow& r : rows) {
    CAPTURE(r.n);
    CHECK(r.revolute_proposed < r.revolute_known);
    const double m = r.n;
    const double expected = r.n % 2 == 0 ? std::sqrt(3.0 * (m - 1) / (m + 1)) : std::sqrt(3.0) * (m - 1) / m;
    CHECK(r.prismatic_known / r.prismatic_proposed == doctest::Approx(expected).epsilon(1e-10));
    // 60 runs estimate an RMS to about 1/sqrt(2 * 60 * k) relative, k = 2 or 3
    // directions: 6-8 %; 30 % is four of those.
    for (const auto& [sim, predicted] : {std::pair{r.revolute_known_sim, r.revolute_known},
                                         std::pair{r.revolute_proposed_sim, r.revolute_proposed},
                                         std::pair{r.prismatic_known_sim, r.prismatic_known},
                                         std::pair{r.prismatic_proposed_sim, r.prismatic_proposed}})
      CHECK(sim == doctest::Approx(predicted).epsilon(0.3));
  }
}

TEST_CASE("fig2 at reduced size: predicted gains 1.8-2.4x; a constant offset moves only the base offsets") {
  ScaraStudyOptions o;
  o.runs = 15;
  const ScaraStudy s = scara_plan_study(parse_model(scara_planar_model_text), o);
  REQUIRE(s.names.size() == 6);
  const Eigen::VectorXd gain = s.predicted_known.cwiseQuotient(s.predicted_proposed);
  CHECK(gain.minCoeff() > 1.8);
  CHECK(gain.maxCoeff() < 2.45);
  // The robot parameters do not see the offset: the two fits differ only by
  // where the solver stops, and its stop rule accepts a Gauss-Newton step of
  // at most 1e-3 sigma, so the fits agree far inside 1e-3 of the smallest
  // predicted sigma. The base offsets shift by exactly the offset.
  CHECK(s.largest_robot_change < 1e-3 * s.predicted_proposed.minCoeff());
  CHECK(s.base_change.x() == doctest::Approx(o.offset.x()).epsilon(1e-6));
  CHECK(s.base_change.y() == doctest::Approx(o.offset.y()).epsilon(1e-6));
  for (std::size_t c = 0; c < s.names.size(); ++c)
    if (s.robot_parameter[c]) CHECK(s.rms_known_offset[static_cast<Eigen::Index>(c)] ==
                                    doctest::Approx(s.rms_known[static_cast<Eigen::Index>(c)]).epsilon(1e-6));
}
