// The complete redundant model (paper eq. 5) reproduces the nominal
// kinematics and has the paper's structure.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <random>

#include "kinematics/block_decomposition.hpp"
#include "analysis/complete_model.hpp"
#include "analysis_fixtures.hpp"
#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"
#include "support/random_model.hpp"

using namespace kinsynth;

namespace {

// Largest entry of the difference of two transforms; with lengths below 2 m
// a correct decomposition agrees to rounding, so 1e-12 has ample margin.
double transform_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// Rx(a) Ry(b) Rz(c), the order of xyz_angles.
Eigen::Matrix3d rotation(double a, double b, double c) {
  return Eigen::Matrix3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()));
}

}  // namespace

TEST_CASE("planar 2R: the paper's model (5) with 20 parameters and Tx1 = 0.25, Tx2 = 0.16") {
  const Model complete = complete_model(testing::reference_robot("planar2r"));
  REQUIRE(complete.parameter_count() == 20);
  const std::vector<std::string> names{"Tx0", "Ty0", "Tz0", "Rx0", "Ry0", "Rz0", "dq1", "Tx1", "Ty1", "Tz1",
                                       "Rx1", "Ry1", "Rz1", "dq2", "Tx2", "Ty2", "Tz2", "Rx2", "Ry2", "Rz2"};
  for (std::size_t i = 0; i < names.size(); ++i) CHECK(complete.parameters[i].name == names[i]);
  for (const Parameter& p : complete.parameters) {
    const double expected = p.name == "Tx1" ? 0.25 : p.name == "Tx2" ? 0.16 : 0.0;
    CHECK(p.nominal == doctest::Approx(expected).epsilon(1e-15));
    CHECK_FALSE(p.fixed);
  }
  CHECK(complete.parameters[*complete.find_parameter("Tz0")].role == ParameterRole::Base);
  CHECK(complete.parameters[*complete.find_parameter("Rz2")].role == ParameterRole::Tool);
}

TEST_CASE("PUMA-560: 48 parameters, same kinematics, limits and tool point") {
  const Model nominal = testing::reference_robot("puma560");
  const Model complete = complete_model(nominal);
  CHECK(complete.parameter_count() == 48);
  REQUIRE(complete.dof() == 6);
  for (std::size_t j = 0; j < 6; ++j) {
    CHECK(complete.joints[j].lower == nominal.joints[j].lower);
    CHECK(complete.joints[j].upper == nominal.joints[j].upper);
    CHECK(complete.joints[j].variable == nominal.joints[j].variable);
  }
  CHECK(complete.tool_point == nominal.tool_point);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = testing::random_joint_values(nominal, rng);
    CHECK(transform_difference(forward_kinematics(nominal, q, nominal.nominal_parameters()),
                               forward_kinematics(complete, q, complete.nominal_parameters())) < 1e-12);
  }
}

TEST_CASE("random models of every form: the complete model reproduces their kinematics") {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 200; ++trial) {
    const Model nominal = testing::random_model(rng);
    const Model complete = complete_model(nominal);
    CHECK(complete.parameter_count() == 6 * (nominal.dof() + 1) + nominal.dof());
    CHECK(complete.free_parameters().size() == complete.parameter_count());
    const Eigen::VectorXd q = testing::random_joint_values(nominal, rng);
    CHECK(transform_difference(forward_kinematics(nominal, q, nominal.nominal_parameters()),
                               forward_kinematics(complete, q, complete.nominal_parameters())) < 1e-12);
  }
}

TEST_CASE("a complete model is its own complete model") {
  const Model once = complete_model(testing::reference_robot("stanford"));
  const Model twice = complete_model(once);
  REQUIRE(twice.parameter_count() == once.parameter_count());
  for (std::size_t i = 0; i < once.parameter_count(); ++i) {
    CHECK(twice.parameters[i].name == once.parameters[i].name);
    CHECK(twice.parameters[i].nominal == doctest::Approx(once.parameters[i].nominal).epsilon(1e-12));
  }
}

TEST_CASE("xyz angles reproduce rotations at and near Ry = +-90 deg") {
  // Close to gimbal lock only a + c (or a - c) is well determined; the
  // rotation still has to come back to rounding (a few ulps of unit
  // entries: two products of three rotations, each a few ulps, so 4e-15),
  // whichever split of a and c is returned.
  constexpr double pi = std::numbers::pi;
  for (const double side : {1.0, -1.0})
    for (const double offset : {0.0, 1e-16, 1e-12, 1e-10, 5e-10, 1e-9, 2e-9, 1e-7, 1e-5})
      for (const auto& [a, c] : {std::pair{0.4, 2.1}, std::pair{-3.0, 0.0}, std::pair{0.0, -1.2}}) {
        const Eigen::Matrix3d r = rotation(a, side * (pi / 2 - offset), c);
        const std::array<double, 3> angles = xyz_angles(r);
        CAPTURE(side);
        CAPTURE(offset);
        CHECK((rotation(angles[0], angles[1], angles[2]) - r).cwiseAbs().maxCoeff() < 4e-15);
      }
  // Away from the lock the angles themselves come back.
  const std::array<double, 3> angles = xyz_angles(rotation(0.4, -1.1, 2.1));
  CHECK(angles[0] == doctest::Approx(0.4).epsilon(1e-14));
  CHECK(angles[1] == doctest::Approx(-1.1).epsilon(1e-14));
  CHECK(angles[2] == doctest::Approx(2.1).epsilon(1e-14));
}

TEST_CASE("xyz angles near Ry = +-90 deg: a right-angle c comes back as the right angle") {
  // Rx(pi) Ry(-(pi - 1.5708)) is Rz(pi) Ry(1.5708) (Rz(pi) = Rx(pi) Ry(pi)),
  // what a URDF's rpy="0 1.5708 0" becomes behind a joint about -x: cos b
  // is 3.7e-6, so the entries that give c carry their rounding amplified
  // 2.7e5 times. c is 0 and a is pi, to the ulp, not c = -3e-11.
  constexpr double pi = std::numbers::pi;
  const Eigen::Matrix3d flange =
      Eigen::Matrix3d(Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(1.5708, Eigen::Vector3d::UnitY()));
  const std::array<double, 3> angles = xyz_angles(flange);
  CHECK(std::abs(angles[0]) == doctest::Approx(pi).epsilon(4e-16));
  CHECK(angles[1] == doctest::Approx(-(pi - 1.5708)).epsilon(1e-15));
  CHECK(angles[2] == 0.0);
  CHECK((rotation(angles[0], angles[1], angles[2]) - flange).cwiseAbs().maxCoeff() < 4e-15);
  // The same for c = +-pi/2 and pi, at several distances from the lock; a c
  // that is no right angle keeps its value (to its conditioning there).
  for (const double offset : {1e-3, 3.7e-6, 1e-7})
    for (const double c : {pi / 2, -pi / 2, pi, 0.3}) {
      CAPTURE(offset);
      CAPTURE(c);
      const Eigen::Matrix3d r = rotation(0.7, pi / 2 - offset, c);
      const std::array<double, 3> back = xyz_angles(r);
      CHECK((rotation(back[0], back[1], back[2]) - r).cwiseAbs().maxCoeff() < 4e-15);
      if (c == 0.3)
        CHECK(back[2] == doctest::Approx(0.3).epsilon(1e-14 / offset));
      else
        CHECK(std::abs(back[2]) == std::abs(c));
      CHECK(back[0] == doctest::Approx(0.7).epsilon(1e-14 / offset));
    }
}

TEST_CASE("block decomposition: closed-form cases, round trips; Ry = 90 deg refused by the Euler form, carried as a constant by the complete model") {
  constexpr double pi = std::numbers::pi;
  // Rx(90 deg) then Rz(-90 deg): the Stanford arm's second block, by hand.
  const Eigen::Isometry3d t = elementary_transform({Motion::Translation, Axis::X}, 0.5) *
                              elementary_transform({Motion::Rotation, Axis::X}, pi / 2) *
                              elementary_transform({Motion::Rotation, Axis::Z}, -pi / 2);
  const BlockValues v = decompose_block(t);
  CHECK(v[0] == doctest::Approx(0.5));
  CHECK(v[1] == 0.0);
  CHECK(v[2] == 0.0);
  CHECK(v[3] == doctest::Approx(pi / 2));
  CHECK(v[4] == 0.0);
  CHECK(v[5] == doctest::Approx(-pi / 2));

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), length(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
    r.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    r.translation() = Eigen::Vector3d(length(rng), length(rng), length(rng));
    CHECK(transform_difference(compose_block(decompose_block(r)), r) < 1e-12);
  }
  CHECK_THROWS_AS(decompose_block(Eigen::Isometry3d(elementary_transform({Motion::Rotation, Axis::Y}, pi / 2))),
                  ModelError);

  // complete_model() carries such a block's rotation as a constant, with
  // its Rx Ry Rz as deviations about it, and reproduces the chain.
  ModelBuilder b("bent");
  b.add_joint({Motion::Rotation, Axis::Z}, "q1");
  b.add_parameter({Motion::Rotation, Axis::Y}, 1, pi / 2);
  b.add_joint({Motion::Rotation, Axis::Z}, "q2");
  const Model bent = std::move(b).build();
  const Model complete = complete_model(bent);
  CHECK(complete.parameter_count() == 6 * 3 + 2);
  for (const double q : {0.0, 0.4, -1.3}) {
    const Eigen::Vector2d qs(q, 1.0 - q);
    CHECK(transform_difference(forward_kinematics(complete, qs, complete.nominal_parameters()),
                               forward_kinematics(bent, qs, bent.nominal_parameters())) < 1e-12);
  }
}

TEST_CASE("tidy_computed drops only the last ulps of rounding, towards a short decimal") {
  CHECK(tidy_computed(1.133 - 0.8) == 0.333);
  CHECK(tidy_computed(1.5708000000000002) == 1.5708);
  CHECK(tidy_computed(-0.10699999999999998) == -0.107);
  CHECK(tidy_computed(1.1102230246251565e-16) == 0.0);
  // Values whose short decimals are further than 4 ulps away keep every digit.
  CHECK(tidy_computed(std::numbers::pi) == std::numbers::pi);
  CHECK(tidy_computed(std::numbers::pi / 2) == std::numbers::pi / 2);
  CHECK(tidy_computed(0.12345678901234568) == 0.12345678901234568);
  // Never more than 4 ulps from the value, and a fixed point.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 3);
  for (int trial = 0; trial < 10000; ++trial) {
    const double v = std::ldexp(mantissa(rng), exponent(rng) * 3);
    const double t = tidy_computed(v);
    CAPTURE(v);
    CHECK(std::abs(t - v) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(v));
    CHECK(tidy_computed(t) == t);
  }
}
