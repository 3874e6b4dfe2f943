// The paper's closed forms for the number of identifiable parameters of a
// complete model (sections 5.1, 5.4, 5.5) and the geometric count s they use.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/measurement.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct ClosedForm {
  std::string name;        // "N", "N_p", "N_r", "N_rp"
  std::string expression;  // "3 + 4r + 2p - 2s"
  std::string source;      // where the paper states it
  int value = 0;
  int revolute = 0;        // r
  int prismatic = 0;       // p
  int singular = 0;        // s (position measurements only)
  std::vector<std::string> singular_joints;  // the joints counted in s, last first
  std::vector<double> singular_distances;    // the tool point's largest distance from each of their axes
  double on_axis_tolerance = 0.0;            // below it a distance counts as zero (kinematics/resolution.hpp)
};

// s: the trailing revolute joints, counted from the last one back, whose axis
// lines pass through the tool point. The test is geometric and repeated at
// every given configuration (columns of `configurations`), since a tool point
// may meet an axis at one configuration only: an axis counts when its
// distance to the tool point stays below on_axis_tolerance() (1e-6 of the
// arm's size, the resolution of the data) at all of them. A prismatic joint
// or the first axis missing the point ends the count. `distances`, when
// given, receives each counted axis's largest distance.
std::vector<std::string> trailing_axes_through_point(const Model& model, const Eigen::Vector3d& tool_point,
                                                     const Eigen::MatrixXd& configurations,
                                                     std::vector<double>* distances = nullptr);

ClosedForm closed_form(const Model& model, MeasurementKind kind, const Eigen::Vector3d& tool_point,
                       const Eigen::MatrixXd& configurations);

}  // namespace kinsynth
