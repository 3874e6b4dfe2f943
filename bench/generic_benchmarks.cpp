// Baselines built from kinsynth's own generic numeric chain: forward
// kinematics and joint Jacobian (DH model), and the identification Jacobian
// of the reduced position model, analytic and by central finite differences
// of the generic forward kinematics.
#include <benchmark/benchmark.h>

#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "puma560_inputs.hpp"
#include "reference_evaluations.hpp"

namespace kinsynth::bench {
namespace {

// Central differences with a step of 1e-6 (m or rad): truncation error
// ~h^2 * |f'''| ~ 1e-12 and rounding ~1e-16 / h ~ 1e-10, both far below
// what an identification needs.
constexpr double fd_step = 1e-6;

// Reuses all storage between calls, as a careful caller would.
struct FiniteDifferenceWorkspace {
  Eigen::VectorXd shifted;
  Eigen::MatrixXd J_position_free;
};

void finite_difference_jacobian(const Puma560Inputs& in, const Eigen::VectorXd& q, FiniteDifferenceWorkspace& ws) {
  const Eigen::Vector3d tool = in.model.tool_point_or_origin();
  const std::vector<std::size_t>& free = in.free_indices;
  ws.shifted = in.parameters;
  for (std::size_t k = 0; k < free.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(free[k]);
    ws.shifted[i] = in.parameters[i] + fd_step;
    const Eigen::Vector3d plus = forward_kinematics(in.model, q, ws.shifted) * tool;
    ws.shifted[i] = in.parameters[i] - fd_step;
    const Eigen::Vector3d minus = forward_kinematics(in.model, q, ws.shifted) * tool;
    ws.shifted[i] = in.parameters[i];
    ws.J_position_free.col(static_cast<Eigen::Index>(k)) = (plus - minus) / (2 * fd_step);
  }
}

void BM_Generic_FkAndJointJacobian(benchmark::State& state) {
  const Puma560Inputs& in = puma560_dh_inputs();
  KinematicsWorkspace ws;
  Eigen::MatrixXd J(6, static_cast<Eigen::Index>(in.model.dof()));
  std::size_t c = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = in.configurations[c];
    Eigen::Isometry3d end = forward_kinematics(in.model, q, in.parameters);
    joint_jacobian(in.model, q, in.parameters, Measurement::Pose, J, ws);
    benchmark::DoNotOptimize(end);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Generic_FkAndJointJacobian);

void BM_FiniteDifference_IdentificationJacobian(benchmark::State& state) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  FiniteDifferenceWorkspace ws;
  ws.J_position_free.resize(3, static_cast<Eigen::Index>(in.free_parameters.size()));
  std::size_t c = 0;
  for (auto _ : state) {
    finite_difference_jacobian(in, in.configurations[c], ws);
    benchmark::DoNotOptimize(ws.J_position_free.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_FiniteDifference_IdentificationJacobian);

void BM_GenericAnalytic_IdentificationJacobian(benchmark::State& state) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  KinematicsWorkspace ws;
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(in.model.parameter_count()));
  std::size_t c = 0;
  for (auto _ : state) {
    identification_jacobian(in.model, in.configurations[c], in.parameters, Measurement::Position, J, ws);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_GenericAnalytic_IdentificationJacobian);

}  // namespace

PoseAndJointJacobian generic_pose_and_jacobian(const Eigen::VectorXd& q) {
  const Puma560Inputs& in = puma560_dh_inputs();
  const Eigen::VectorXd nominal = in.model.nominal_parameters();
  const Eigen::Isometry3d end = forward_kinematics(in.model, q, nominal);
  return {end * in.model.tool_point_or_origin(), end.linear(),
          joint_jacobian(in.model, q, nominal, Measurement::Pose)};
}

Eigen::MatrixXd finite_difference_identification_jacobian(const Eigen::VectorXd& q) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  FiniteDifferenceWorkspace ws;
  ws.J_position_free.resize(3, static_cast<Eigen::Index>(in.free_parameters.size()));
  finite_difference_jacobian(in, q, ws);
  return ws.J_position_free;
}

Eigen::Vector3d generic_reduced_position(const Eigen::VectorXd& q) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  return forward_kinematics(in.model, q, in.parameters) * in.model.tool_point_or_origin();
}

Eigen::MatrixXd generic_identification_jacobian(const Eigen::VectorXd& q) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  const Eigen::MatrixXd all = identification_jacobian(in.model, q, in.parameters, Measurement::Position);
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(in.free_indices.size()));
  for (std::size_t k = 0; k < in.free_indices.size(); ++k)
    J.col(static_cast<Eigen::Index>(k)) = all.col(static_cast<Eigen::Index>(in.free_indices[k]));
  return J;
}

}  // namespace kinsynth::bench
