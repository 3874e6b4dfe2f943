// Closed-form identification of one joint axis (paper section 5.2).
//
// Moving one joint alone, the tool point traces a circle (revolute) or a
// line (prismatic). With images p_i = [r cos q_i, r sin q_i, 0] or
// [0, 0, q_i] of the joint readings, the measured points satisfy
// g_i = mu R p_i + t (eq. 9); R, t and mu follow from an SVD of the centred
// cross-covariance (eq. 11-15), without nominal parameters, the measuring
// system's placement or the exact tool point.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "error/error.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct AxisObservations {
  JointType type = JointType::Revolute;
  std::vector<double> q;         // joint readings
  Eigen::Matrix3Xd points;       // measured tool points g_i, one per column
  double radius_guess = 1.0;     // r of the images (revolute only); mu absorbs its error
};

struct IdentifiedAxis {
  // Frame of the axis in the measuring frame: z along the axis, origin at
  // the circle's centre (revolute) or at the line's point for q = 0
  // (prismatic); for a revolute joint x points at the tool point at q = 0.
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  double scale = 1.0;            // mu of eq. (9)
  double radius = 0.0;           // mu * r: the circle's radius (revolute)
  double rms_residual = 0.0;     // sqrt(F / m) at the optimum, metres
};

// Throws InputError when fewer than three readings are given or
// the readings do not span the motion (all equal).
IdentifiedAxis identify_axis(const AxisObservations& obs);

// The image p(q) of a joint reading: [r cos q, r sin q, 0] or [0, 0, q].
Eigen::Vector3d axis_image(JointType type, double q, double radius);

// The model of eq. (16)-(17) from axis frames identified with the other
// joints at `rest` (one reading per joint; the paper's zero where empty):
// the base block holds frame 1, block i the transform from axis i, turned
// to its rest reading, to axis i+1, and the tool point, measured at rest,
// in the last axis frame turned likewise. The model is then
// F_1 R(q_1 - r_1) F_1^-1 ... F_n R(q_n - r_n) F_n^-1 applied to the tool
// point: at the rest readings the arm at rest, and each joint's motion
// about its axis from there. Blocks are [Tx Ty Tz Rx Ry Rz] with
// R = Rx Ry Rz. Joint variables, types and limits are those of `joints`
// (one axis per joint).
Model model_from_axes(const std::vector<IdentifiedAxis>& axes, const Model& joints,
                      const Eigen::Vector3d& tool_point_at_rest, const Eigen::VectorXd& rest,
                      const std::string& name);

}  // namespace kinsynth
