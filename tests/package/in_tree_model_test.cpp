// kinsynth_add_model() inside kinsynth's own build: the planar 2R arm's code
// is generated at build time, synthesised by default, with a strategy, or
// as written, and each variant's nominal pose is the arm's closed form.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "planar2r.hpp"
#include "planar2r_as_written.hpp"
#include "planar2r_bjl.hpp"

namespace kinsynth::testing {
namespace {

namespace generated = kinsynth::generated;

// Link lengths of examples/robots/planar2r.kin.
constexpr double link1 = 0.25;
constexpr double link2 = 0.16;

template <class Kinematics>
std::vector<std::string_view> names_of() {
  return {Kinematics::parameter_names.begin(), Kinematics::parameter_names.end()};
}

// x = l1 cos q1 + l2 cos(q1 + q2), y = l1 sin q1 + l2 sin(q1 + q2), and the
// end frame turned by q1 + q2 about z, whatever parameters the model has.
template <class Kinematics>
void check_nominal_closed_form() {
  // 1e-14 m: a handful of double operations on values below 1 m.
  constexpr double tolerance = 1e-14;
  REQUIRE(Kinematics::dof == 2);
  for (const std::array<double, 2> q : {std::array{0.0, 0.0}, std::array{0.4, -1.3}, std::array{-2.7, 2.2}}) {
    std::array<double, 3> position{};
    std::array<double, 9> rotation{};
    Kinematics::forward_kinematics(q.data(), Kinematics::model_parameters.data(), rotation.data(), position.data());
    INFO("q = " << q[0] << ", " << q[1]);
    CHECK(std::abs(position[0] - (link1 * std::cos(q[0]) + link2 * std::cos(q[0] + q[1]))) < tolerance);
    CHECK(std::abs(position[1] - (link1 * std::sin(q[0]) + link2 * std::sin(q[0] + q[1]))) < tolerance);
    CHECK(std::abs(position[2]) < tolerance);
    CHECK(std::abs(rotation[0] - std::cos(q[0] + q[1])) < tolerance);
    CHECK(std::abs(rotation[3] - std::sin(q[0] + q[1])) < tolerance);

    std::array<double, Kinematics::measurement_size> measured{};
    Kinematics::measure(q.data(), Kinematics::model_parameters.data(), measured.data(),
                        static_cast<double*>(nullptr));
    for (std::size_t i = 0; i < 3; ++i) CHECK(std::abs(measured[i] - position[i]) < tolerance);
  }
}

TEST_CASE("the default is the model synthesised for the measurement") {
  using Kinematics = generated::planar2r::Kinematics;
  CHECK(Kinematics::measurement_size == 3);
  check_nominal_closed_form<Kinematics>();
}

TEST_CASE("STRATEGY reaches the synthesis: BJL gives the paper's model") {
  // Paper, section 4.2, strategy BJL for the planar arm with the whole pose
  // measured: [Tx Ty Tz Rx Ry Rz]_0 Rz(q1)deg [Tx Rx Ry]_1 Rz(q2) [Tx Ty Rx Ry]_2.
  using Kinematics = generated::planar2r_bjl::Kinematics;
  CHECK(Kinematics::measurement_size == 6);
  CHECK(names_of<Kinematics>() == std::vector<std::string_view>{"Tx0", "Ty0", "Tz0", "Rx0", "Ry0", "Rz0", "Tx1",
                                                                "Rx1", "Ry1", "dq2", "Tx2", "Ty2", "Rx2", "Ry2"});
  check_nominal_closed_form<Kinematics>();
}

TEST_CASE("AS_WRITTEN keeps the model file's own parameters") {
  // planar2r.kin: Rz(q1) [Tx]_1 Rz(q2) [Tx]_2, each joint with its offset.
  using Kinematics = generated::planar2r_as_written::Kinematics;
  CHECK(names_of<Kinematics>() == std::vector<std::string_view>{"dq1", "Tx1", "dq2", "Tx2"});
  CHECK(Kinematics::model_parameters == std::array{0.0, link1, 0.0, link2});
  check_nominal_closed_form<Kinematics>();
}

}  // namespace
}  // namespace kinsynth::testing
