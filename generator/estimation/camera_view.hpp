// The poses a camera or tracker can measure: the frame it sees (a marker
// on the tool, or for a camera on the flange the fixed target) within its
// field of view, within a range of distances, and turned towards it. Random
// configurations put a marker behind the camera or edge-on as often as in
// view; a plan of poses the rig cannot measure is no plan.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "kinematics/jacobian.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct CameraView {
  // The full cone angle about the camera's z axis (its optical axis) that
  // the seen frame's origin must lie in (radians); 0 for any direction, as
  // a tracker that turns to its reflector.
  double field_of_view = 0;
  // The largest angle between the seen frame's z axis and the line of
  // sight, either way round (a marker's z out of its face, a board's z into
  // it); 0 for any, pi/6 for a reflector's acceptance angle of +-30 deg.
  double max_tilt = 0;
  double min_distance = 0, max_distance = std::numeric_limits<double>::infinity();  // metres
  // The camera is on the flange: the seen frame is the measuring frame, and
  // the measured pose is read inverted (--inverse-poses).
  bool camera_on_end = false;
};

// Whether the rig sees the frame: `measured` is the pose a relative rig
// measures (the end frame, with the tool point, in the measuring frame).
bool in_view(const CameraView& view, const MeasuredPose& measured);

// The columns of `candidates` (configurations) in view for `rigged`, the
// robot with its measuring frame in front (with_measuring_frame) at its
// nominal values.
std::vector<Eigen::Index> configurations_in_view(const Model& rigged, const Eigen::MatrixXd& candidates,
                                                 const CameraView& view);

}  // namespace kinsynth
