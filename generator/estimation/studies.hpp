// The paper's two simulation studies (sections 6.1 and 7), computed.
//
// Fig. 1: the axis direction error eps_w (eq. 25, 27) against the number of
// readings n, for a revolute Rz(q) and a prismatic Tz(q) joint, with the
// known plan (readings spread uniformly over the allowed range, ends
// included) and the proposed one (eq. 26'; half at each end of a stroke);
// predicted by the covariance and measured over simulated axis
// identifications (paper 5.2).
//
// Fig. 2: the SCARA of section 7 as the planar RzRz arm with base offsets
// (a1 = 250 mm, a2 = 160 mm; parameters x0, y0, dq1, a1, dq2, a2), 16
// position measurements with sigma = 0.2 mm: known plan {0,30,60,90}^2 deg,
// proposed {+90,-90}^2 deg with every combination 4 times; the RMS error of
// every parameter over the runs, and the same runs with a constant offset
// added to every measurement (inaccurate placement of the measuring system).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth {

struct AxisStudyOptions {
  int first = 5, last = 20;           // numbers of readings n
  double revolute_lower = -1.5707963267948966, revolute_upper = 1.5707963267948966;  // rad
  double prismatic_lower = 0.0, prismatic_upper = 0.4;  // m
  double radius = 0.25;               // m, of the tool point's circle
  double sigma = 0.2e-3;              // m, per coordinate
  int runs = 200;                     // simulated identifications per point
  std::uint64_t seed = 1;
};

struct AxisStudyRow {
  int n = 0;
  double revolute_known = 0, revolute_proposed = 0;      // predicted eps_w, rad
  double prismatic_known = 0, prismatic_proposed = 0;
  double revolute_known_sim = 0, revolute_proposed_sim = 0;  // RMS over the runs, rad
  double prismatic_known_sim = 0, prismatic_proposed_sim = 0;
};

std::vector<AxisStudyRow> axis_plan_study(const AxisStudyOptions& options);

struct ScaraStudyOptions {
  int runs = 100;
  std::uint64_t seed = 1;
  double sigma = 0.2e-3;
  Eigen::Vector3d offset{2e-3, -1.5e-3, 0.0};  // constant measurement offset, m
};

struct ScaraStudy {
  std::vector<std::string> names;            // x0 y0 ... in the model's order
  std::vector<bool> robot_parameter;         // false for the base offsets Tx0, Ty0
  Eigen::VectorXd predicted_known, predicted_proposed;  // sqrt(diag cov), eq. (28)
  Eigen::VectorXd rms_known, rms_proposed;              // over the runs
  Eigen::VectorXd rms_known_offset, rms_proposed_offset;  // the same runs with the offset
  // Largest change of a robot parameter's estimate that the offset caused,
  // over all runs and both plans; and the base offsets' mean change.
  double largest_robot_change = 0;
  Eigen::Vector2d base_change = Eigen::Vector2d::Zero();
};

// The two plans of section 7, one configuration per column: known
// {0,30,60,90}^2 deg, proposed {+90,-90}^2 deg with each combination 4 times.
struct Section7Plans {
  Eigen::MatrixXd known, proposed;
};
Section7Plans section7_plans();

// `planar` is the arm [Tx Ty]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2 with a1, a2 as
// nominal Tx1, Tx2 (the caller reads it; see scara_planar_model_text).
ScaraStudy scara_plan_study(const Model& planar, const ScaraStudyOptions& options);

// The model text of the section-7 arm.
inline constexpr const char* scara_planar_model_text =
    "robot scara_planar\nchain [Tx Ty]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 250 mm\nTx2 = 160 mm\n";

}  // namespace kinsynth
