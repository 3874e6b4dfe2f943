// The baseline a skilled engineer writes by hand for the PUMA-560: the
// chain as a recurrence of elementary factors on a fixed-size frame, with
// everything that depends on the parameters alone (the sines and cosines of
// the DH twists and of the reduced model's rotation parameters, the frame
// before the first joint) computed once per parameter vector, outside the
// per-pose call, and one sincos per joint per call. No allocation, no
// generic machinery, inline like the generated code: what that code has to
// beat.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth::bench::lean {

// A frame: rotation row-major (R[3 * row + column]: column k is the frame's
// k-th axis in the base frame), then the origin.
struct Frame {
  double R[9];
  double p[3];
};

// F = F * Rot_axis(angle) with c, s its cosine and sine: about axis a the
// columns i = a+1 and j = a+2 (mod 3) turn, i' = c i + s j, j' = c j - s i.
template <int Axis>
inline void rotate(Frame& f, double c, double s) noexcept {
  constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
  for (int r = 0; r < 3; ++r) {
    const double ci = f.R[3 * r + i], cj = f.R[3 * r + j];
    f.R[3 * r + i] = c * ci + s * cj;
    f.R[3 * r + j] = c * cj - s * ci;
  }
}

// F = F * Trans_axis(v): the origin moves along the frame's axis.
template <int Axis>
inline void translate(Frame& f, double v) noexcept {
  for (int r = 0; r < 3; ++r) f.p[r] += v * f.R[3 * r + Axis];
}

// The point at `local` in frame f, in base coordinates.
inline void point(const Frame& f, const std::array<double, 3>& local, double* out) noexcept {
  for (int r = 0; r < 3; ++r)
    out[r] = f.p[r] + f.R[3 * r] * local[0] + f.R[3 * r + 1] * local[1] + f.R[3 * r + 2] * local[2];
}

// Column k of a row-major 3 x Columns matrix J: w x (t - o), the motion of
// the point t under a unit rotation about the axis w through o.
template <int Columns>
inline void rotation_column(const double* w, const double* d, double* J, int k) noexcept {
  J[k] = w[1] * d[2] - w[2] * d[1];
  J[Columns + k] = w[2] * d[0] - w[0] * d[2];
  J[2 * Columns + k] = w[0] * d[1] - w[1] * d[0];
}

// --- The DH model of examples/robots/puma560.kin (24 free parameters) ------
// Link i is Rz(q_i + dq_i) Tz(d_i) Tx(a_i) Rx(alpha_i), then the tool point.
struct DhChain {
  std::array<double, 6> theta_offset, d, a, cos_alpha, sin_alpha;
  std::array<double, 3> tool;
};
// The parameters by name from the model's parameter vector (all of them,
// Model::parameters order), twist trig included: once per parameter vector.
DhChain prepare_dh(const Model& model, const Eigen::VectorXd& parameters);

namespace detail {

// The joints' sines and cosines, all first: the library calls then follow
// one another and the recurrence's arithmetic does not wait between them
// (measured 20 % faster for FK + joint Jacobian than computing each where
// it is used).
inline void joint_trig(const DhChain& c, const double* q, double* cosine, double* sine) noexcept {
  for (int i = 0; i < 6; ++i) {
    const double theta = q[i] + c.theta_offset[static_cast<std::size_t>(i)];
    cosine[i] = std::cos(theta);
    sine[i] = std::sin(theta);
  }
}

// The first link from the base frame, written out: A_1 itself.
inline void first_dh_link(const DhChain& c, double ct, double st, Frame& f) noexcept {
  const double ca = c.cos_alpha[0], sa = c.sin_alpha[0];
  f.R[0] = ct, f.R[1] = -st * ca, f.R[2] = st * sa;
  f.R[3] = st, f.R[4] = ct * ca, f.R[5] = -ct * sa;
  f.R[6] = 0, f.R[7] = sa, f.R[8] = ca;
  f.p[0] = c.a[0] * ct, f.p[1] = c.a[0] * st, f.p[2] = c.d[0];
}

// F = F * Rz(theta) Tz(d) Tx(a) Rx(alpha).
inline void dh_link(const DhChain& c, int i, double ct, double st, Frame& f) noexcept {
  rotate<2>(f, ct, st);
  translate<2>(f, c.d[static_cast<std::size_t>(i)]);
  translate<0>(f, c.a[static_cast<std::size_t>(i)]);
  rotate<0>(f, c.cos_alpha[static_cast<std::size_t>(i)], c.sin_alpha[static_cast<std::size_t>(i)]);
}

}  // namespace detail

// End rotation (row-major 3x3) and tool point.
inline void dh_forward_kinematics(const DhChain& c, const double* q, double* rotation, double* position) noexcept {
  double ct[6], st[6];
  detail::joint_trig(c, q, ct, st);
  Frame f;
  detail::first_dh_link(c, ct[0], st[0], f);
  for (int i = 1; i < 6; ++i) detail::dh_link(c, i, ct[i], st[i], f);
  point(f, c.tool, position);
  for (int k = 0; k < 9; ++k) rotation[k] = f.R[k];
}

// The same and the 6 x 6 row-major joint Jacobian of the tool point
// (position rows, then angular rows, base frame): column i is z_i x (t - o_i)
// over z_i, with z_i, o_i the axis and origin of joint i.
inline void dh_pose_and_joint_jacobian(const DhChain& c, const double* q, double* rotation, double* position,
                                       double* J) noexcept {
  double ct[6], st[6];
  detail::joint_trig(c, q, ct, st);
  Frame f;
  double axis[6][3], origin[6][3];
  detail::first_dh_link(c, ct[0], st[0], f);
  for (int i = 1; i < 6; ++i) {
    for (int r = 0; r < 3; ++r) axis[i][r] = f.R[3 * r + 2], origin[i][r] = f.p[r];
    detail::dh_link(c, i, ct[i], st[i], f);
  }
  point(f, c.tool, position);
  for (int k = 0; k < 9; ++k) rotation[k] = f.R[k];
  // Joint 1 turns about the base z axis through the base origin.
  J[0] = -position[1], J[6] = position[0], J[12] = 0;
  J[18] = 0, J[24] = 0, J[30] = 1;
  for (int i = 1; i < 6; ++i) {
    const double d[3] = {position[0] - origin[i][0], position[1] - origin[i][1], position[2] - origin[i][2]};
    rotation_column<6>(axis[i], d, J, i);
    J[18 + i] = axis[i][0], J[24 + i] = axis[i][1], J[30 + i] = axis[i][2];
  }
}

// --- The reduced position model (25 parameters) ------------------------------
// What `kinsynth synthesize puma560 --measure position` gives:
//   [Tx Ty Tz Rx Ry]_0 Rz(q1) [Tx Ty Rx]_1 Rz(q2) [Tx Rx Ry]_2 Rz(q3)
//   [Tx Ty Tz° Rx]_3 Rz(q4) [Tx Ty Tz° Rx]_4 Rz(q5) [Ty Rx°]_5 Rz(q6)° [Tx Ty]_6
// (° fixed), with its identification Jacobian of the tool position by the
// elementary motions: a translation's column is its axis, a rotation's is
// axis x (tool - origin).
struct ReducedChain {
  // The base block is constant: the frame before joint 1, and the axes of
  // Rx0, Ry0 and joint 1, which all turn about its origin.
  Frame base;
  double axis_Rx0[3], axis_Ry0[3], axis_q1[3];
  double dq1, Tx1, Ty1, dq2, Tx2, dq3, Tx3, Ty3, Tz3, dq4, Tx4, Ty4, Tz4, dq5, Ty5, Tx6, Ty6;
  double c_Rx1, s_Rx1, c_Rx2, s_Rx2, c_Ry2, s_Ry2, c_Rx3, s_Rx3, c_Rx4, s_Rx4, c_Rx5, s_Rx5;
  std::array<double, 3> tool;
};
inline constexpr int reduced_parameter_count = 25;
// Throws std::runtime_error when the model is not the reduced model above
// with its free parameters in chain order.
ReducedChain prepare_reduced(const Model& model, const Eigen::VectorXd& parameters);

// g (3, the tool point) and J_g_params (3 x 25 row-major, the model's
// free-parameter order, which is the chain's).
inline void reduced_measure(const ReducedChain& c, const double* q, double* g, double* J) noexcept {
  constexpr int n = reduced_parameter_count;
  // A translation along axis a of the current frame: its column is that axis.
  const auto translation_column = [J](const Frame& f, int a, int k) {
    J[k] = f.R[a], J[n + k] = f.R[3 + a], J[2 * n + k] = f.R[6 + a];
  };
  // Rotations about one origin share the lever t - o; record the axes and
  // the origin as the pass goes, and form the columns once t is known.
  double o1[3], o2[3], o3[3], o4[3];
  double w_Rx1[3], w_q2[3], w_Rx2[3], w_Ry2[3], w_q3[3], w_Rx3[3], w_q4[3], w_Rx4[3], w_q5[3];
  const auto axis = [](const Frame& f, int a, double* w) {
    w[0] = f.R[a], w[1] = f.R[3 + a], w[2] = f.R[6 + a];
  };
  const auto origin = [](const Frame& f, double* o) { o[0] = f.p[0], o[1] = f.p[1], o[2] = f.p[2]; };

  // Each joint's sine and cosine where it is used: here (unlike in the DH
  // chain) computing them all first measured 20 % slower.
  Frame f = c.base;
  rotate<2>(f, std::cos(q[0] + c.dq1), std::sin(q[0] + c.dq1));
  translation_column(f, 0, 6);
  translate<0>(f, c.Tx1);
  translation_column(f, 1, 7);
  translate<1>(f, c.Ty1);
  origin(f, o1);
  axis(f, 0, w_Rx1);
  rotate<0>(f, c.c_Rx1, c.s_Rx1);
  axis(f, 2, w_q2);
  rotate<2>(f, std::cos(q[1] + c.dq2), std::sin(q[1] + c.dq2));
  translation_column(f, 0, 10);
  translate<0>(f, c.Tx2);
  origin(f, o2);
  axis(f, 0, w_Rx2);
  rotate<0>(f, c.c_Rx2, c.s_Rx2);
  axis(f, 1, w_Ry2);
  rotate<1>(f, c.c_Ry2, c.s_Ry2);
  axis(f, 2, w_q3);
  rotate<2>(f, std::cos(q[2] + c.dq3), std::sin(q[2] + c.dq3));
  translation_column(f, 0, 14);
  translate<0>(f, c.Tx3);
  translation_column(f, 1, 15);
  translate<1>(f, c.Ty3);
  translate<2>(f, c.Tz3);
  origin(f, o3);
  axis(f, 0, w_Rx3);
  rotate<0>(f, c.c_Rx3, c.s_Rx3);
  axis(f, 2, w_q4);
  rotate<2>(f, std::cos(q[3] + c.dq4), std::sin(q[3] + c.dq4));
  translation_column(f, 0, 18);
  translate<0>(f, c.Tx4);
  translation_column(f, 1, 19);
  translate<1>(f, c.Ty4);
  translate<2>(f, c.Tz4);
  origin(f, o4);
  axis(f, 0, w_Rx4);
  rotate<0>(f, c.c_Rx4, c.s_Rx4);
  axis(f, 2, w_q5);
  rotate<2>(f, std::cos(q[4] + c.dq5), std::sin(q[4] + c.dq5));
  translation_column(f, 1, 22);
  translate<1>(f, c.Ty5);
  rotate<0>(f, c.c_Rx5, c.s_Rx5);
  rotate<2>(f, std::cos(q[5]), std::sin(q[5]));
  translation_column(f, 0, 23);
  translate<0>(f, c.Tx6);
  translation_column(f, 1, 24);
  translate<1>(f, c.Ty6);
  point(f, c.tool, g);

  // The base translations move the point along the base axes.
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) J[r * n + k] = r == k ? 1.0 : 0.0;
  const auto lever = [g](const double* o, double* d) {
    d[0] = g[0] - o[0], d[1] = g[1] - o[1], d[2] = g[2] - o[2];
  };
  double d[3];
  lever(c.base.p, d);
  rotation_column<n>(c.axis_Rx0, d, J, 3);
  rotation_column<n>(c.axis_Ry0, d, J, 4);
  rotation_column<n>(c.axis_q1, d, J, 5);
  lever(o1, d);
  rotation_column<n>(w_Rx1, d, J, 8);
  rotation_column<n>(w_q2, d, J, 9);
  lever(o2, d);
  rotation_column<n>(w_Rx2, d, J, 11);
  rotation_column<n>(w_Ry2, d, J, 12);
  rotation_column<n>(w_q3, d, J, 13);
  lever(o3, d);
  rotation_column<n>(w_Rx3, d, J, 16);
  rotation_column<n>(w_q4, d, J, 17);
  lever(o4, d);
  rotation_column<n>(w_Rx4, d, J, 20);
  rotation_column<n>(w_q5, d, J, 21);
}

}  // namespace kinsynth::bench::lean
