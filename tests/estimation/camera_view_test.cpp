// in_view on poses whose angles are known: a marker on the optical axis,
// off it, turned, and the same seen by a camera on the flange.
#include <doctest/doctest.h>

#include <numbers>

#include <Eigen/Geometry>

#include "estimation/camera_view.hpp"

using namespace kinsynth;

namespace {

constexpr double deg = std::numbers::pi / 180;

MeasuredPose pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& r) { return {p, r}; }

Eigen::Matrix3d turn_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

}  // namespace

TEST_CASE("in_view: the field of view, the tilt either way and the distance") {
  CameraView view;
  view.field_of_view = 60 * deg;  // 30 deg off the axis at most
  view.max_tilt = 40 * deg;
  view.min_distance = 0.5;
  view.max_distance = 2.0;
  // 1 m along the axis, facing the camera (z towards it) or away (a board's z).
  CHECK(in_view(view, pose({0, 0, 1}, turn_y(std::numbers::pi))));
  CHECK(in_view(view, pose({0, 0, 1}, Eigen::Matrix3d::Identity())));
  // 29 and 31 deg off the axis, its z along the line of sight.
  for (const double off : {29.0, 31.0}) {
    const Eigen::Vector3d p(std::sin(off * deg), 0, std::cos(off * deg));
    CHECK(in_view(view, pose(p, turn_y(off * deg))) == (off < 30));
  }
  // On the axis, turned 39 and 41 deg from the line of sight.
  CHECK(in_view(view, pose({0, 0, 1}, turn_y(39 * deg))));
  CHECK_FALSE(in_view(view, pose({0, 0, 1}, turn_y(41 * deg))));
  // Too near, too far, behind.
  CHECK_FALSE(in_view(view, pose({0, 0, 0.4}, Eigen::Matrix3d::Identity())));
  CHECK_FALSE(in_view(view, pose({0, 0, 2.1}, Eigen::Matrix3d::Identity())));
  CHECK_FALSE(in_view(view, pose({0, 0, -1}, Eigen::Matrix3d::Identity())));
  // A camera on the flange: the measured pose is the end frame in the
  // target's frame; 1 m above the target looking down at it (the camera's z
  // along -z of the target) sees it on its axis.
  view.camera_on_end = true;
  CHECK(in_view(view, pose({0, 0, 1}, turn_y(std::numbers::pi))));
  // Looking up, away from the target: behind the camera.
  CHECK_FALSE(in_view(view, pose({0, 0, 1}, Eigen::Matrix3d::Identity())));
}
