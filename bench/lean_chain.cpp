#include "lean_chain.hpp"

#include <stdexcept>
#include <string>

namespace kinsynth::bench::lean {
namespace {

double parameter(const Model& model, const Eigen::VectorXd& parameters, const std::string& name) {
  const auto index = model.find_parameter(name);
  if (!index) throw std::runtime_error("lean chain: the model has no parameter " + name);
  return parameters[static_cast<Eigen::Index>(*index)];
}

std::array<double, 3> tool_of(const Model& model) {
  const Eigen::Vector3d tool = model.tool_point_or_origin();
  return {tool[0], tool[1], tool[2]};
}

// The reduced model's free parameters in chain order, the order of the
// columns reduced_measure writes.
constexpr const char* reduced_names[reduced_parameter_count] = {
    "Tx0", "Ty0", "Tz0", "Rx0", "Ry0", "dq1", "Tx1", "Ty1", "Rx1", "dq2", "Tx2", "Rx2", "Ry2",
    "dq3", "Tx3", "Ty3", "Rx3", "dq4", "Tx4", "Ty4", "Rx4", "dq5", "Ty5", "Tx6", "Ty6"};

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
  chain.tool = tool_of(model);
  return chain;
}

ReducedChain prepare_reduced(const Model& model, const Eigen::VectorXd& parameters) {
  const std::vector<std::size_t> free = model.free_parameters();
  if (free.size() != static_cast<std::size_t>(reduced_parameter_count))
    throw std::runtime_error("lean chain: the reduced PUMA-560 model has 25 free parameters, this one " +
                             std::to_string(free.size()));
  for (std::size_t k = 0; k < free.size(); ++k) {
    const auto index = model.find_parameter(reduced_names[k]);
    if (!index || *index != free[k])
      throw std::runtime_error(std::string("lean chain: free parameter ") + std::to_string(k + 1) + " is not " +
                               reduced_names[k]);
  }
  const auto value = [&](const char* name) { return parameter(model, parameters, name); };
  if (value("dq6") != 0.0) throw std::runtime_error("lean chain: dq6 must be fixed at 0");
  ReducedChain c{};
  // The base block Tx0 Ty0 Tz0 Rx0 Ry0: its frame, and the axes its
  // rotations and joint 1 turn about, all through its origin.
  const double cx = std::cos(value("Rx0")), sx = std::sin(value("Rx0"));
  const double cy = std::cos(value("Ry0")), sy = std::sin(value("Ry0"));
  c.base = Frame{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {value("Tx0"), value("Ty0"), value("Tz0")}};
  rotate<0>(c.base, cx, sx);
  rotate<1>(c.base, cy, sy);
  c.axis_Rx0[0] = 1, c.axis_Rx0[1] = 0, c.axis_Rx0[2] = 0;
  c.axis_Ry0[0] = 0, c.axis_Ry0[1] = cx, c.axis_Ry0[2] = sx;
  for (int r = 0; r < 3; ++r) c.axis_q1[r] = c.base.R[3 * r + 2];
  c.dq1 = value("dq1"), c.Tx1 = value("Tx1"), c.Ty1 = value("Ty1"), c.dq2 = value("dq2"), c.Tx2 = value("Tx2");
  c.dq3 = value("dq3"), c.Tx3 = value("Tx3"), c.Ty3 = value("Ty3"), c.Tz3 = value("Tz3"), c.dq4 = value("dq4");
  c.Tx4 = value("Tx4"), c.Ty4 = value("Ty4"), c.Tz4 = value("Tz4"), c.dq5 = value("dq5"), c.Ty5 = value("Ty5");
  c.Tx6 = value("Tx6"), c.Ty6 = value("Ty6");
  const auto trig = [&](const char* name, double& cosine, double& sine) {
    cosine = std::cos(value(name));
    sine = std::sin(value(name));
  };
  trig("Rx1", c.c_Rx1, c.s_Rx1);
  trig("Rx2", c.c_Rx2, c.s_Rx2);
  trig("Ry2", c.c_Ry2, c.s_Ry2);
  trig("Rx3", c.c_Rx3, c.s_Rx3);
  trig("Rx4", c.c_Rx4, c.s_Rx4);
  trig("Rx5", c.c_Rx5, c.s_Rx5);  // fixed, at nominal
  c.tool = tool_of(model);
  return c;
}

}  // namespace kinsynth::bench::lean
