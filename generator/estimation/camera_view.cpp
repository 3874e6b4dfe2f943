#include "estimation/camera_view.hpp"

#include <algorithm>
#include <cmath>

namespace kinsynth {

bool in_view(const CameraView& view, const MeasuredPose& measured) {
  // The seen frame in the camera's frame.
  Eigen::Vector3d position = measured.position;
  Eigen::Matrix3d rotation = measured.rotation;
  if (view.camera_on_end) {
    rotation = measured.rotation.transpose();
    position = -(rotation * measured.position);
  }
  const double distance = position.norm();
  if (!(distance >= view.min_distance && distance <= view.max_distance)) return false;
  if (distance == 0) return view.field_of_view == 0 && view.max_tilt == 0;
  const Eigen::Vector3d sight = position / distance;
  // Angles by their cosines, clamped: rounding may take a cosine past 1.
  if (view.field_of_view > 0 && std::clamp(sight.z(), -1.0, 1.0) < std::cos(view.field_of_view / 2)) return false;
  if (view.max_tilt > 0 && std::min(1.0, std::abs(rotation.col(2).dot(sight))) < std::cos(view.max_tilt)) return false;
  return true;
}

std::vector<Eigen::Index> configurations_in_view(const Model& rigged, const Eigen::MatrixXd& candidates,
                                                 const CameraView& view) {
  const Eigen::VectorXd params = rigged.nominal_parameters();
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < candidates.cols(); ++i)
    if (in_view(view, measured_pose(rigged, candidates.col(i), params))) kept.push_back(i);
  return kept;
}

}  // namespace kinsynth
