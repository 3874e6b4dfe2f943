// The lean hand-written chain (lean_chain.hpp) on the same inputs as the
// generated code: forward kinematics, FK + joint Jacobian one pose per call
// and pose by pose over the whole pool, and the identification Jacobian of
// the reduced position model. Its parameter-only trigonometry is prepared
// once, outside the timed loop, as the generated code's prepared calls are.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <vector>

#include "lean_chain.hpp"
#include "puma560_inputs.hpp"
#include "reference_evaluations.hpp"

namespace kinsynth::bench {
namespace {

constexpr int dof = 6;

void BM_Lean_ForwardKinematics(benchmark::State& state) {
  const Puma560Inputs& in = puma560_dh_inputs();
  const lean::DhChain chain = lean::prepare_dh(in.model, in.parameters);
  const std::vector<double> q = packed_configurations();
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::size_t c = 0;
  for (auto _ : state) {
    lean::dh_forward_kinematics(chain, q.data() + dof * c, rotation.data(), position.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Lean_ForwardKinematics);

void BM_Lean_PoseAndJointJacobian(benchmark::State& state) {
  const Puma560Inputs& in = puma560_dh_inputs();
  const lean::DhChain chain = lean::prepare_dh(in.model, in.parameters);
  const std::vector<double> q = packed_configurations();
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    lean::dh_pose_and_joint_jacobian(chain, q.data() + dof * c, rotation.data(), position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Lean_PoseAndJointJacobian);

// The whole pool per iteration, outputs laid out like the generated batch
// entry point's, so the compiler may overlap consecutive poses.
void BM_Lean_PoseAndJointJacobianPoseByPose(benchmark::State& state) {
  const Puma560Inputs& in = puma560_dh_inputs();
  const lean::DhChain chain = lean::prepare_dh(in.model, in.parameters);
  const std::vector<double> q = packed_configurations();
  constexpr std::size_t count = configuration_count;
  std::vector<double> rotation(9 * count), position(3 * count), J(6 * dof * count);
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i)
      lean::dh_pose_and_joint_jacobian(chain, q.data() + dof * i, rotation.data() + 9 * i, position.data() + 3 * i,
                                       J.data() + 6 * dof * i);
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = static_cast<double>(count);
}
BENCHMARK(BM_Lean_PoseAndJointJacobianPoseByPose);

void BM_Lean_IdentificationJacobian(benchmark::State& state) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  const lean::ReducedChain chain = lean::prepare_reduced(in.model, in.parameters);
  const std::vector<double> q = packed_configurations();
  std::array<double, 3> g{};
  std::array<double, 3 * lean::reduced_parameter_count> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    lean::reduced_measure(chain, q.data() + dof * c, g.data(), J.data());
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Lean_IdentificationJacobian);

void BM_Lean_IdentificationJacobianPoseByPose(benchmark::State& state) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  const lean::ReducedChain chain = lean::prepare_reduced(in.model, in.parameters);
  const std::vector<double> q = packed_configurations();
  constexpr std::size_t count = configuration_count;
  constexpr std::size_t size = 3 * lean::reduced_parameter_count;
  std::vector<double> g(3 * count), J(size * count);
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i)
      lean::reduced_measure(chain, q.data() + dof * i, g.data() + 3 * i, J.data() + size * i);
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = static_cast<double>(count);
}
BENCHMARK(BM_Lean_IdentificationJacobianPoseByPose);

}  // namespace

PoseAndJointJacobian lean_pose_and_jacobian(const Eigen::VectorXd& q) {
  const Puma560Inputs& in = puma560_dh_inputs();
  const lean::DhChain chain = lean::prepare_dh(in.model, in.model.nominal_parameters());
  std::array<double, 9> rotation{}, fk_rotation{};
  std::array<double, 3> position{}, fk_position{};
  std::array<double, 6 * dof> J{};
  lean::dh_pose_and_joint_jacobian(chain, q.data(), rotation.data(), position.data(), J.data());
  // The forward kinematics alone must give the same pose to rounding (the
  // two may contract different products into fused multiply-adds); a
  // difference shows as a wrong position in the comparison.
  lean::dh_forward_kinematics(chain, q.data(), fk_rotation.data(), fk_position.data());
  PoseAndJointJacobian out;
  out.position = Eigen::Map<const Eigen::Vector3d>(position.data());
  const double pose_difference =
      std::max((Eigen::Map<const Eigen::Vector3d>(fk_position.data()) - out.position).cwiseAbs().maxCoeff(),
               (Eigen::Map<const Eigen::Matrix<double, 9, 1>>(fk_rotation.data()) -
                Eigen::Map<const Eigen::Matrix<double, 9, 1>>(rotation.data()))
                   .cwiseAbs()
                   .maxCoeff());
  if (pose_difference > 1e-14) out.position += Eigen::Vector3d::Ones();
  out.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data());
  out.joint_jacobian = Eigen::Map<const Eigen::Matrix<double, 6, dof, Eigen::RowMajor>>(J.data());
  return out;
}

Eigen::MatrixXd lean_identification_jacobian(const Eigen::VectorXd& q, Eigen::Vector3d& g) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  const lean::ReducedChain chain = lean::prepare_reduced(in.model, in.parameters);
  std::array<double, 3 * lean::reduced_parameter_count> J{};
  lean::reduced_measure(chain, q.data(), g.data(), J.data());
  return Eigen::Map<const Eigen::Matrix<double, 3, lean::reduced_parameter_count, Eigen::RowMajor>>(J.data());
}

}  // namespace kinsynth::bench
