#include "lean_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kinsynth::bench::lean {
namespace {

// Element (row, column) of a row-major rotation.
inline double& at(Frame& f, int row, int column) { return f.R[static_cast<std::size_t>(3 * row + column)]; }

// F = F * Rot_axis(angle): about axis a the columns i = a+1 and j = a+2 (mod
// 3) turn, i' = c i + s j and j' = c j - s i.
template <int Axis>
inline void rotate(Frame& f, double c, double s) {
  constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
  for (int r = 0; r < 3; ++r) {
    const double ci = at(f, r, i), cj = at(f, r, j);
    at(f, r, i) = c * ci + s * cj;
    at(f, r, j) = c * cj - s * ci;
  }
}

// F = F * Trans_axis(v): the origin moves along the frame's axis.
template <int Axis>
inline void translate(Frame& f, double v) {
  for (int r = 0; r < 3; ++r) f.p[static_cast<std::size_t>(r)] += v * at(f, r, Axis);
}

inline Frame identity() {
  Frame f{};
  f.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return f;
}

inline std::array<double, 3> tool_point(Frame& f, const std::array<double, 3>& tool) {
  std::array<double, 3> t{};
  for (int r = 0; r < 3; ++r)
    t[static_cast<std::size_t>(r)] =
        f.p[static_cast<std::size_t>(r)] + at(f, r, 0) * tool[0] + at(f, r, 1) * tool[1] + at(f, r, 2) * tool[2];
  return t;
}

double parameter(const Model& model, const Eigen::VectorXd& parameters, const std::string& name) {
  const auto index = model.find_parameter(name);
  if (!index) throw std::runtime_error("lean chain: the model has no parameter " + name);
  return parameters[static_cast<Eigen::Index>(*index)];
}

}  // namespace

DhChain prepare_dh(const Model& model, const Eigen::VectorXd& parameters) {
  if (model.dof() != 6) throw std::runtime_error("lean chain: the DH PUMA-560 has 6 joints");
  DhChain chain{};
  for (std::size_t i = 0; i < 6; ++i) {
    const std::string link = std::to_string(i + 1);
    chain.theta_offset[i] = parameter(model, parameters, "dq" + link);
    chain.d[i] = parameter(model, parameters, "Tz" + link);
    chain.a[i] = parameter(model, parameters, "Tx" + link);
    const double alpha = parameter(model, parameters, "Rx" + link);
    chain.cos_alpha[i] = std::cos(alpha);
    chain.sin_alpha[i] = std::sin(alpha);
  }
  const Eigen::Vector3d tool = model.tool_point_or_origin();
  chain.tool = {tool[0], tool[1], tool[2]};
  return chain;
}

void dh_pose_and_joint_jacobian(const DhChain& chain, const double* q, double* rotation, double* position,
                                double* J_pose_q) noexcept {
  Frame f = identity();
  std::array<std::array<double, 3>, 6> axis, origin;
  for (std::size_t i = 0; i < 6; ++i) {
    axis[i] = {at(f, 0, 2), at(f, 1, 2), at(f, 2, 2)};
    origin[i] = f.p;
    const double theta = q[i] + chain.theta_offset[i];
    rotate<2>(f, std::cos(theta), std::sin(theta));
    translate<2>(f, chain.d[i]);
    translate<0>(f, chain.a[i]);
    rotate<0>(f, chain.cos_alpha[i], chain.sin_alpha[i]);
  }
  const std::array<double, 3> tool = tool_point(f, chain.tool);
  for (int k = 0; k < 9; ++k) rotation[k] = f.R[static_cast<std::size_t>(k)];
  for (int r = 0; r < 3; ++r) position[r] = tool[static_cast<std::size_t>(r)];
  for (std::size_t i = 0; i < 6; ++i) {
    const std::array<double, 3>& w = axis[i];
    const double d0 = tool[0] - origin[i][0], d1 = tool[1] - origin[i][1], d2 = tool[2] - origin[i][2];
    J_pose_q[0 * 6 + i] = w[1] * d2 - w[2] * d1;
    J_pose_q[1 * 6 + i] = w[2] * d0 - w[0] * d2;
    J_pose_q[2 * 6 + i] = w[0] * d1 - w[1] * d0;
    J_pose_q[3 * 6 + i] = w[0];
    J_pose_q[4 * 6 + i] = w[1];
    J_pose_q[5 * 6 + i] = w[2];
  }
}

void dh_forward_kinematics(const DhChain& chain, const double* q, double* rotation, double* position) noexcept {
  Frame f = identity();
  for (std::size_t i = 0; i < 6; ++i) {
    const double theta = q[i] + chain.theta_offset[i];
    rotate<2>(f, std::cos(theta), std::sin(theta));
    translate<2>(f, chain.d[i]);
    translate<0>(f, chain.a[i]);
    rotate<0>(f, chain.cos_alpha[i], chain.sin_alpha[i]);
  }
  const std::array<double, 3> tool = tool_point(f, chain.tool);
  for (int k = 0; k < 9; ++k) rotation[k] = f.R[static_cast<std::size_t>(k)];
  for (int r = 0; r < 3; ++r) position[r] = tool[static_cast<std::size_t>(r)];
}

namespace {

// The 25 identified factors of the reduced model in chain order, and
// whether each is a rotation.
constexpr const char* reduced_names[25] = {"Tx0", "Ty0", "Tz0", "Rx0", "Ry0", "dq1", "Tx1", "Ty1", "Rx1",
                                           "dq2", "Tx2", "Rx2", "Ry2", "dq3", "Tx3", "Ty3", "Rx3", "dq4",
                                           "Tx4", "Ty4", "Rx4", "dq5", "Ty5", "Tx6", "Ty6"};

// What the forward pass records per identified factor: its axis in the
// base frame and, for a rotation, the origin it turns about.
struct Motion {
  std::array<double, 3> axis;
  std::array<double, 3> origin;
  bool rotation;
};

template <int Axis>
inline void record(const Frame& f, bool rotation, Motion& m) {
  m.axis = {f.R[Axis], f.R[3 + Axis], f.R[6 + Axis]};
  m.origin = f.p;
  m.rotation = rotation;
}

}  // namespace

ReducedChain prepare_reduced(const Model& model, const Eigen::VectorXd& parameters) {
  const std::vector<std::size_t> free = model.free_parameters();
  if (free.size() != 25) throw std::runtime_error("lean chain: the reduced PUMA-560 model has 25 parameters");
  ReducedChain c{};
  for (std::size_t k = 0; k < 25; ++k) {
    const auto index = model.find_parameter(reduced_names[k]);
    int column = -1;
    for (std::size_t i = 0; i < free.size(); ++i)
      if (index && free[i] == *index) column = static_cast<int>(i);
    if (column < 0) throw std::runtime_error(std::string("lean chain: no free parameter ") + reduced_names[k]);
    c.column[k] = column;
  }
  const auto value = [&](const char* name) { return parameter(model, parameters, name); };
  c.Tx0 = value("Tx0"), c.Ty0 = value("Ty0"), c.Tz0 = value("Tz0"), c.dq1 = value("dq1"), c.Tx1 = value("Tx1");
  c.Ty1 = value("Ty1"), c.dq2 = value("dq2"), c.Tx2 = value("Tx2"), c.dq3 = value("dq3"), c.Tx3 = value("Tx3");
  c.Ty3 = value("Ty3"), c.Tz3 = value("Tz3"), c.dq4 = value("dq4"), c.Tx4 = value("Tx4"), c.Ty4 = value("Ty4");
  c.Tz4 = value("Tz4"), c.dq5 = value("dq5"), c.Ty5 = value("Ty5"), c.Tx6 = value("Tx6"), c.Ty6 = value("Ty6");
  const auto trig = [&](const char* name, double& cosine, double& sine) {
    cosine = std::cos(value(name));
    sine = std::sin(value(name));
  };
  trig("Rx0", c.c_Rx0, c.s_Rx0);
  trig("Ry0", c.c_Ry0, c.s_Ry0);
  trig("Rx1", c.c_Rx1, c.s_Rx1);
  trig("Rx2", c.c_Rx2, c.s_Rx2);
  trig("Ry2", c.c_Ry2, c.s_Ry2);
  trig("Rx3", c.c_Rx3, c.s_Rx3);
  trig("Rx4", c.c_Rx4, c.s_Rx4);
  trig("Rx5", c.c_Rx5, c.s_Rx5);  // fixed, at nominal
  if (std::abs(value("dq6")) != 0.0) throw std::runtime_error("lean chain: dq6 must be fixed at 0");
  const Eigen::Vector3d tool = model.tool_point_or_origin();
  c.tool = {tool[0], tool[1], tool[2]};
  return c;
}

void reduced_measure(const ReducedChain& c, const double* q, double* g, double* J_g_params) noexcept {
  Frame f = identity();
  std::array<Motion, 25> m;
  const auto joint = [&](int k, double angle) {
    record<2>(f, true, m[static_cast<std::size_t>(k)]);
    rotate<2>(f, std::cos(angle), std::sin(angle));
  };
  translate<0>(f, c.Tx0);
  record<0>(f, false, m[0]);
  translate<1>(f, c.Ty0);
  record<1>(f, false, m[1]);
  translate<2>(f, c.Tz0);
  record<2>(f, false, m[2]);
  rotate<0>(f, c.c_Rx0, c.s_Rx0);
  record<0>(f, true, m[3]);
  rotate<1>(f, c.c_Ry0, c.s_Ry0);
  record<1>(f, true, m[4]);
  joint(5, q[0] + c.dq1);
  translate<0>(f, c.Tx1);
  record<0>(f, false, m[6]);
  translate<1>(f, c.Ty1);
  record<1>(f, false, m[7]);
  rotate<0>(f, c.c_Rx1, c.s_Rx1);
  record<0>(f, true, m[8]);
  joint(9, q[1] + c.dq2);
  translate<0>(f, c.Tx2);
  record<0>(f, false, m[10]);
  rotate<0>(f, c.c_Rx2, c.s_Rx2);
  record<0>(f, true, m[11]);
  rotate<1>(f, c.c_Ry2, c.s_Ry2);
  record<1>(f, true, m[12]);
  joint(13, q[2] + c.dq3);
  translate<0>(f, c.Tx3);
  record<0>(f, false, m[14]);
  translate<1>(f, c.Ty3);
  record<1>(f, false, m[15]);
  translate<2>(f, c.Tz3);
  rotate<0>(f, c.c_Rx3, c.s_Rx3);
  record<0>(f, true, m[16]);
  joint(17, q[3] + c.dq4);
  translate<0>(f, c.Tx4);
  record<0>(f, false, m[18]);
  translate<1>(f, c.Ty4);
  record<1>(f, false, m[19]);
  translate<2>(f, c.Tz4);
  rotate<0>(f, c.c_Rx4, c.s_Rx4);
  record<0>(f, true, m[20]);
  joint(21, q[4] + c.dq5);
  translate<1>(f, c.Ty5);
  record<1>(f, false, m[22]);
  rotate<0>(f, c.c_Rx5, c.s_Rx5);
  rotate<2>(f, std::cos(q[5]), std::sin(q[5]));
  translate<0>(f, c.Tx6);
  record<0>(f, false, m[23]);
  translate<1>(f, c.Ty6);
  record<1>(f, false, m[24]);
  const std::array<double, 3> tool = tool_point(f, c.tool);
  for (int r = 0; r < 3; ++r) g[r] = tool[static_cast<std::size_t>(r)];
  for (std::size_t k = 0; k < 25; ++k) {
    const std::array<double, 3>& w = m[k].axis;
    double* column = J_g_params + c.column[k];
    if (!m[k].rotation) {
      column[0] = w[0];
      column[25] = w[1];
      column[50] = w[2];
      continue;
    }
    const double d0 = tool[0] - m[k].origin[0], d1 = tool[1] - m[k].origin[1], d2 = tool[2] - m[k].origin[2];
    column[0] = w[1] * d2 - w[2] * d1;
    column[25] = w[2] * d0 - w[0] * d2;
    column[50] = w[0] * d1 - w[1] * d0;
  }
}

}  // namespace kinsynth::bench::lean
