// The baseline a skilled engineer writes by hand for the PUMA-560: the
// chain as a recurrence of elementary factors on a fixed-size frame, with
// every sine and cosine of a parameter angle (the DH twists, the reduced
// model's rotation parameters) computed once per parameter vector, outside
// the per-pose call, and one sincos per joint per call. No allocation, no
// generic machinery: what the generated code has to beat.
#pragma once

#include <array>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth::bench::lean {

// A frame: rotation row-major, then the origin.
struct Frame {
  std::array<double, 9> R;
  std::array<double, 3> p;
};

// The DH model of examples/robots/puma560.kin (24 free parameters):
// link i is Rz(q_i + dq_i) Tz(d_i) Tx(a_i) Rx(alpha_i), then the tool point.
struct DhChain {
  std::array<double, 6> theta_offset, d, a, cos_alpha, sin_alpha;
  std::array<double, 3> tool;
};
// The parameters by name from the model's parameter vector (all of them,
// Model::parameters order), twist trig included: once per parameter vector.
DhChain prepare_dh(const Model& model, const Eigen::VectorXd& parameters);
// Rotation (row-major 3x3), tool point and the 6 x 6 row-major joint
// Jacobian of the tool point (position rows, then angular rows).
void dh_pose_and_joint_jacobian(const DhChain& chain, const double* q, double* rotation, double* position,
                                double* J_pose_q) noexcept;
void dh_forward_kinematics(const DhChain& chain, const double* q, double* rotation, double* position) noexcept;

// The reduced position model that `kinsynth synthesize puma560 --measure
// position` gives (25 parameters):
//   [Tx Ty Tz Rx Ry]_0 Rz(q1) [Tx Ty Rx]_1 Rz(q2) [Tx Rx Ry]_2 Rz(q3)
//   [Tx Ty Tz° Rx]_3 Rz(q4) [Tx Ty Tz° Rx]_4 Rz(q5) [Ty Rx°]_5 Rz(q6)° [Tx Ty]_6
// written out factor by factor, with its identification Jacobian of the
// tool position by differential transforms (a translation's column is its
// axis, a rotation's is axis x (tool - origin)).
struct ReducedChain {
  // Values of the 25 parameters by role, and the trig of the rotations.
  double Tx0, Ty0, Tz0, dq1, Tx1, Ty1, dq2, Tx2, dq3, Tx3, Ty3, Tz3, dq4, Tx4, Ty4, Tz4, dq5, Ty5, Tx6, Ty6;
  double c_Rx0, s_Rx0, c_Ry0, s_Ry0, c_Rx1, s_Rx1, c_Rx2, s_Rx2, c_Ry2, s_Ry2, c_Rx3, s_Rx3, c_Rx4, s_Rx4, c_Rx5,
      s_Rx5;
  std::array<double, 3> tool;
  // Column of J_g_params for each of the 25 factors above, in the model's
  // free-parameter order.
  std::array<int, 25> column;
};
// Throws std::runtime_error when the model is not the reduced model above.
ReducedChain prepare_reduced(const Model& model, const Eigen::VectorXd& parameters);
// g (3) and J_g_params (3 x 25, row-major).
void reduced_measure(const ReducedChain& chain, const double* q, double* g, double* J_g_params) noexcept;

}  // namespace kinsynth::bench::lean
