// The closed-form J_a^T J_a and its determinant (paper eq. 30, 31) equal the
// numeric ones built from the analytic identification Jacobian, at random
// plans; and they have the product forms derived by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "kinematics/jacobian.hpp"
#include "error/error.hpp"
#include "parse/parser.hpp"
#include "symbolic/information_matrix.hpp"

using namespace kinsynth;
using namespace kinsynth::symbolic;

namespace {

// det(sum_i J_i^T J_i) over the model's non-fixed columns, each length
// column with non-zero nominal L scaled by L when `normalise`.
double numeric_determinant(const Model& model, const Eigen::MatrixXd& plan, bool normalise) {
  const std::vector<std::size_t> free = model.free_parameters();
  const auto p = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index i = 0; i < plan.cols(); ++i) {
    const Eigen::MatrixXd all =
        identification_jacobian(model, plan.col(i), model.nominal_parameters(), Measurement::Position);
    Eigen::MatrixXd J(3, p);
    for (Eigen::Index c = 0; c < p; ++c) {
      const Parameter& par = model.parameters[free[static_cast<std::size_t>(c)]];
      const double scale = normalise && par.motion.motion == Motion::Translation && par.nominal != 0 ? par.nominal : 1.0;
      J.col(c) = scale * all.col(static_cast<Eigen::Index>(free[static_cast<std::size_t>(c)]));
    }
    info += J.transpose() * J;
  }
  return info.determinant();
}

// Per-configuration values in DerivedInformation::per_configuration order,
// from the meaning of each symbol.
std::vector<std::vector<double>> values_of(const Model& model, const DerivedInformation& d, const Eigen::MatrixXd& plan) {
  std::vector<std::vector<double>> out;
  for (Eigen::Index i = 0; i < plan.cols(); ++i) {
    std::vector<double> v;
    std::size_t k = 0;
    for (std::size_t j = 0; j < model.dof(); ++j) {
      const double q = plan(static_cast<Eigen::Index>(j), i);
      if (model.joints[j].type == JointType::Revolute) {
        v.push_back(std::cos(q));
        v.push_back(std::sin(q));
        k += 2;
      } else {
        v.push_back(q);
        ++k;
      }
    }
    REQUIRE(k == d.per_configuration.size());
    out.push_back(v);
  }
  return out;
}

const PlanSum& sum_of(const DerivedInformation& d, const GiNaC::ex& monomial) {
  for (const PlanSum& s : d.sums)
    if ((s.monomial - monomial).is_zero()) return s;
  FAIL("no sum of the monomial");
  return d.sums.front();
}

}  // namespace

TEST_CASE("chain (29): det(J_a^T J_a) is m^3 Sxx Syy (Sxx Syy - Sxy^2) in the tool-point coordinates") {
  const Model model = parse_model("chain [Tz Rx Ry Rz]_0 Tx(q1) [Rz]_1 Ty(q2)\n", "chain29");
  REQUIRE(model.free_parameters().size() == 7);
  const DerivedInformation d = derive_information(model, {});
  REQUIRE(d.information.rows() == 7);
  // Both joint values are tool-point coordinates: x = q1, y = q2.
  REQUIRE(d.per_configuration.size() == 2);
  CHECK(d.per_configuration[0].get_name() == "x");
  CHECK(d.per_configuration[1].get_name() == "y");
  // A product of several polynomial factors, not one expanded sum.
  CHECK(GiNaC::is_a<GiNaC::mul>(d.factored));
  CHECK(GiNaC::is_a<GiNaC::mul>(d.centred_factored));
  CHECK(d.centred_factored.nops() >= 3);

  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int trial = 0; trial < 6; ++trial) {
    const int m = 4 + trial;
    Eigen::MatrixXd plan(2, m);
    for (int i = 0; i < m; ++i) {
      plan(0, i) = u(rng);
      plan(1, i) = u(rng);
    }
    const double numeric = numeric_determinant(model, plan, false);
    const auto values = values_of(model, d, plan);
    CAPTURE(m);
    CHECK(evaluate_at_plan(d, d.determinant, values) == doctest::Approx(numeric).epsilon(1e-9));
    CHECK(evaluate_at_plan(d, d.factored, values) == doctest::Approx(numeric).epsilon(1e-9));
    CHECK(evaluate_at_plan(d, d.centred_factored, values) == doctest::Approx(numeric).epsilon(1e-9));
    // The hand derivation: columns Tz0, Rx0, Ry0 act on z alone as
    // (1, y, -x); Rz0 - Rz1 = x e_y, so dq1, Rz1 act on x as (1, -y) and dq2,
    // Rz0 on y as (1, x). det = det Gram(1, x, y) * det Gram(1, x) * det Gram(1, y).
    const Eigen::VectorXd x = plan.row(0).transpose(), y = plan.row(1).transpose();
    const double mx = x.mean(), my = y.mean();
    const double sxx = (x.array() - mx).square().sum(), syy = (y.array() - my).square().sum();
    const double sxy = ((x.array() - mx) * (y.array() - my)).sum();
    CHECK(numeric == doctest::Approx(std::pow(m, 3) * sxx * syy * (sxx * syy - sxy * sxy)).epsilon(1e-9));
  }
}

TEST_CASE("chain (29): the conditions are Sxy = 0 and the spreads as large as possible") {
  const Model model = parse_model("chain [Tz Rx Ry Rz]_0 Tx(q1) [Rz]_1 Ty(q2)\n", "chain29");
  const DerivedInformation d = derive_information(model, {});
  int stationary = 0, grows = 0, centre_free = 0;
  for (const OptimalityCondition& c : d.conditions) {
    if (c.kind == OptimalityCondition::Kind::Stationary) {
      ++stationary;
      CHECK(c.value.is_zero());  // S(x,y) = 0
      bool cross = false;
      for (const CentredMoment& cm : d.centred)
        if ((cm.symbol - c.quantity).is_zero()) cross = !(cm.u - cm.v).is_zero();
      CHECK(cross);
    }
    grows += c.kind == OptimalityCondition::Kind::Grows;
    centre_free += c.kind == OptimalityCondition::Kind::CentreFree;
  }
  CHECK(stationary == 1);
  CHECK(grows == 2);
  CHECK(centre_free == 1);
}

TEST_CASE("planar two-link arm, lengths normalised: det = a1^4 a2^4 [(sum cos q2)^2 + (sum sin q2)^2 - m^2]^2, eq. (31)") {
  const Model model = parse_model("chain Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 0.25 m\nTx2 = 0.16 m\n", "planar");
  InformationOptions options;
  options.normalise_lengths = true;
  const DerivedInformation d = derive_information(model, options);
  REQUIRE(d.lengths.size() == 2);
  const GiNaC::symbol a1 = d.lengths[0], a2 = d.lengths[1];
  const GiNaC::ex m = d.sums.front().symbol;
  const GiNaC::ex C = sum_of(d, d.per_configuration[2]).symbol;  // sum cos q2
  const GiNaC::ex S = sum_of(d, d.per_configuration[3]).symbol;  // sum sin q2
  const GiNaC::ex paper31 = GiNaC::pow(GiNaC::pow(C, 2) + GiNaC::pow(S, 2) - GiNaC::pow(m, 2), 2);
  CHECK(GiNaC::normal(d.determinant - GiNaC::pow(a1, 4) * GiNaC::pow(a2, 4) * paper31).is_zero());
  // Nothing of q1 is left: the determinant is invariant to turning the arm.
  for (const PlanSum& sum : d.sums)
    if (sum.monomial.has(d.per_configuration[0]) || sum.monomial.has(d.per_configuration[1]))
      CHECK_FALSE(d.determinant.has(sum.symbol));

  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int m_count : {3, 5, 8}) {
    Eigen::MatrixXd plan(2, m_count);
    for (int i = 0; i < m_count; ++i) {
      plan(0, i) = u(rng);
      plan(1, i) = u(rng);
    }
    const double numeric = numeric_determinant(model, plan, true);
    const auto values = values_of(model, d, plan);
    CHECK(evaluate_at_plan(d, d.factored, values) == doctest::Approx(numeric).epsilon(1e-9));
    double c = 0, s = 0;
    for (int i = 0; i < m_count; ++i) {
      c += std::cos(plan(1, i));
      s += std::sin(plan(1, i));
    }
    const double expected = std::pow(0.25, 4) * std::pow(0.16, 4) * std::pow(c * c + s * s - m_count * m_count, 2);
    CHECK(numeric == doctest::Approx(expected).epsilon(1e-9));
  }
  // The conditions: sum cos q2 = 0 and sum sin q2 = 0 (eq. 26').
  int found = 0;
  for (const OptimalityCondition& cond : d.conditions) {
    if (cond.kind != OptimalityCondition::Kind::Stationary) continue;
    CHECK(cond.value.is_zero());
    found += (cond.quantity - C).is_zero() || (cond.quantity - S).is_zero();
  }
  CHECK(found == 2);
}

TEST_CASE("without the normalisation the planar determinant differs from (31) by a1^2 a2^2") {
  const Model model = parse_model("chain Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 0.25 m\nTx2 = 0.16 m\n", "planar");
  const DerivedInformation d = derive_information(model, {});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Eigen::MatrixXd plan(2, 6);
  for (int i = 0; i < 6; ++i) {
      plan(0, i) = u(rng);
      plan(1, i) = u(rng);
    }
  const double numeric = numeric_determinant(model, plan, false);
  CHECK(evaluate_at_plan(d, d.factored, values_of(model, d, plan)) == doctest::Approx(numeric).epsilon(1e-9));
}

TEST_CASE("derive refuses models it cannot write in closed form") {
  const Model big = parse_model("chain [Tx Ty Tz Rx Ry Rz]_0 Rz(q1) [Tx Ty Rx Ry]_1 Rz(q2) [Tx Ty Rx Ry]_2\n", "big");
  CHECK_THROWS_AS(derive_information(big, {}), kinsynth::InputError);
  const Model oblique = parse_model("chain [Tx]_0 Rx(30deg) Rz(q1) [Tx]_1\nTx1 = 1 m\n", "oblique");
  CHECK_THROWS_AS(derive_information(oblique, {}), kinsynth::InputError);
}
