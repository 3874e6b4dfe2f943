// The closed-form start of a relative rig (measuring_frame.hpp) on code
// generated for a UR5 seen by a camera at an unknown place (relative-pose):
// the placement it registers against a chosen one (exact where the robot is
// nominal; within the robot's errors otherwise), and the identification
// started from it, against the simulated truth.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kinsynth/runtime/measuring_frame.hpp"
#include "kinsynth/runtime/runtime.hpp"
#include "puma560_position.hpp"
#include "synthetic_measurements.hpp"
#include "ur5_relative_pose.hpp"

namespace kinsynth {
namespace {

using K = generated::ur5_relative_pose::Kinematics;
constexpr int p = K::parameter_count;

// A camera 2.3 m away, turned 143 deg about a tilted axis: far outside
// where least squares from the identity placement can be trusted.
runtime::ParameterVector<K> with_placement(runtime::ParameterVector<K> params) {
  const double placement[6] = {2.1, -0.4, 0.8, 0.2, -0.35, 2.5};
  for (int k = 0; k < 6; ++k) params[p - 6 + k] = placement[k];
  return params;
}

double placement_error(const runtime::ParameterVector<K>& a, const runtime::ParameterVector<K>& b) {
  return (a.tail<6>() - b.tail<6>()).cwiseAbs().maxCoeff();
}

TEST_CASE("a generated relative model carries a measuring frame; a plain one does not") {
  static_assert(runtime::has_measuring_frame<K>());
  static_assert(!runtime::has_measuring_frame<generated::puma560_position::Kinematics>());
  using P = generated::puma560_position::Kinematics;
  std::mt19937 rng(3);
  const auto q = testing::random_configurations<P>(10, 2.0, rng);
  const runtime::MeasurementSamples<P> g = runtime::MeasurementSamples<P>::Zero(3, 10);
  runtime::ParameterVector<P> params = testing::nominal<P>();
  const auto before = params;
  const auto r = runtime::register_measuring_frame<P>(q, g, params);
  REQUIRE(r.problem != nullptr);
  CHECK(std::string(r.problem).find("no measuring frame") != std::string::npos);
  CHECK(params == before);
}

TEST_CASE("the registered placement of a nominal robot is the true one") {
  std::mt19937 rng(11);
  const auto q = testing::random_configurations<K>(40, 2.5, rng);
  const auto truth = with_placement(testing::nominal<K>());
  const auto g = testing::simulate<K>(q, truth, 0.0, rng);
  runtime::ParameterVector<K> start = testing::nominal<K>();
  const auto r = runtime::register_measuring_frame<K>(q, g, start);
  REQUIRE(r.problem == nullptr);
  CHECK(r.rms_residual < 1e-12);
  CHECK(placement_error(start, truth) < 1e-12);
  CHECK((start.head<p - 6>() - truth.head<p - 6>()).cwiseAbs().maxCoeff() == 0.0);  // the robot untouched
}

TEST_CASE("from the registered placement, the identification recovers the robot and the placement") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> error(-0.002, 0.002);
  auto truth = with_placement(testing::nominal<K>());
  for (int i = 0; i < p - 6; ++i) truth[i] += error(rng);
  const auto q = testing::random_configurations<K>(200, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 0.0, rng);
  runtime::ParameterVector<K> estimate = testing::nominal<K>();
  const auto r = runtime::register_measuring_frame<K>(q, g, estimate);
  REQUIRE(r.problem == nullptr);
  // The robot's errors of 2 mm and 2 mrad move the start by as much, no more.
  CHECK(placement_error(estimate, truth) < 0.05);
  CHECK(r.rms_residual > 1e-4);
  runtime::IdentificationWorkspace<K> ws;
  const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
  INFO(summary.message());
  CHECK(summary.converged());
  CHECK((estimate - truth).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("register_measuring_frame refuses what it cannot fit, leaving the parameters") {
  std::mt19937 rng(13);
  const auto q = testing::random_configurations<K>(2, 2.5, rng);
  const auto g = testing::simulate<K>(q, with_placement(testing::nominal<K>()), 0.0, rng);
  runtime::ParameterVector<K> params = testing::nominal<K>();
  const auto before = params;
  const auto r = runtime::register_measuring_frame<K>(q, g, params);
  REQUIRE(r.problem != nullptr);
  CHECK(std::string(r.problem) == "fewer than three points");
  CHECK(params == before);
}

}  // namespace
}  // namespace kinsynth
