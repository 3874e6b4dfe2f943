// The count s of trailing revolute axes through the tool point, found from
// the geometry, and the closed forms built on it.
#include <doctest/doctest.h>

#include "analysis/closed_form.hpp"
#include "analysis/complete_model.hpp"
#include "analysis/joint_sampling.hpp"
#include "analysis_fixtures.hpp"

using namespace kinsynth;

namespace {

std::vector<std::string> trailing(const std::string& robot, const Eigen::Vector3d& tool) {
  const Model model = testing::reference_robot(robot);
  return trailing_axes_through_point(model, tool, sample_configurations(model, 8, 1));
}

}  // namespace

TEST_CASE("trailing axes through the tool point") {
  // PUMA-560's wrist axes 4, 5, 6 meet at the origin of the last frame;
  // axis 6 is the frame's z axis.
  CHECK(trailing("puma560", {0, 0, 0.1}) == std::vector<std::string>{"q6"});
  CHECK(trailing("puma560", {0, 0, 0}) == std::vector<std::string>{"q6", "q5", "q4"});
  CHECK(trailing("puma560", {0.05, 0.02, 0.1}).empty());
  // SCARA: the roll axis passes through the tool point; the prismatic joint
  // before it ends the count even though axes 1 and 2 are parallel to it.
  CHECK(trailing("scara", {0, 0, -0.05}) == std::vector<std::string>{"q4"});
}

TEST_CASE("closed forms: N = 6+4r+2p, N_p = 3+4r+2p-2s, N_r = 4r+2p, 4r+2p-3-2s") {
  const Model stanford = complete_model(testing::reference_robot("stanford"));  // r = 5, p = 1
  const Eigen::MatrixXd q = sample_configurations(stanford, 8, 1);
  const Eigen::Vector3d on_axis(0, 0, 0.05), off_axis(0.03, 0, 0.05);
  CHECK(closed_form(stanford, MeasurementKind::Pose, on_axis, q).value == 28);
  CHECK(closed_form(stanford, MeasurementKind::Position, on_axis, q).value == 23);
  CHECK(closed_form(stanford, MeasurementKind::Position, off_axis, q).value == 25);
  CHECK(closed_form(stanford, MeasurementKind::RelativePose, on_axis, q).value == 22);
  CHECK(closed_form(stanford, MeasurementKind::RelativePosition, on_axis, q).value == 17);
  CHECK(closed_form(stanford, MeasurementKind::RelativePosition, off_axis, q).value == 19);
  const ClosedForm f = closed_form(stanford, MeasurementKind::Position, on_axis, q);
  CHECK(f.revolute == 5);
  CHECK(f.prismatic == 1);
  CHECK(f.singular == 1);
  CHECK(f.name == "N_p");
}
