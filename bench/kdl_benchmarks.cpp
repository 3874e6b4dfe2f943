// The external baseline: Orocos KDL's recursive forward kinematics and
// joint-to-Jacobian solvers on the same PUMA-560 chain.
#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "kdl_puma560.hpp"
#include "kdl_reduced_chain.hpp"
#include "puma560_inputs.hpp"
#include "reference_evaluations.hpp"

namespace kinsynth::bench {
namespace {

// KDL's joint arrays are built once per configuration outside the timed
// loop, so only the solvers are measured.
std::vector<KDL::JntArray> kdl_configurations() {
  std::vector<KDL::JntArray> out;
  for (const Eigen::VectorXd& q : puma560_dh_inputs().configurations) {
    KDL::JntArray a(static_cast<unsigned>(q.size()));
    a.data = q;
    out.push_back(a);
  }
  return out;
}

void BM_KDL_FkAndJointJacobian(benchmark::State& state) {
  const KDL::Chain chain = kdl_puma560_chain();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jacobian_solver(chain);
  const std::vector<KDL::JntArray> configurations = kdl_configurations();
  KDL::Frame end;
  KDL::Jacobian J(chain.getNrOfJoints());
  std::size_t c = 0;
  for (auto _ : state) {
    fk.JntToCart(configurations[c], end);
    jacobian_solver.JntToJac(configurations[c], J);
    benchmark::DoNotOptimize(end);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_KDL_FkAndJointJacobian);

// Central differences with the step of the generic finite differences
// (generic_benchmarks.cpp: 1e-6, error ~1e-10).
constexpr double kdl_fd_step = 1e-6;

void BM_KDLFiniteDifference_IdentificationJacobian(benchmark::State& state) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  KdlReducedChain chain(in.model, in.parameters);
  const std::vector<KDL::JntArray> configurations = kdl_configurations();
  Eigen::Matrix<double, 3, 25> J;
  std::size_t c = 0;
  for (auto _ : state) {
    chain.identification_jacobian(configurations[c], kdl_fd_step, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_KDLFiniteDifference_IdentificationJacobian);

}  // namespace

bool kdl_available() { return true; }

PoseAndJointJacobian kdl_pose_and_jacobian(const Eigen::VectorXd& q) {
  const KDL::Chain chain = kdl_puma560_chain();
  KDL::JntArray joints(static_cast<unsigned>(q.size()));
  joints.data = q;
  KDL::Frame end;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(joints, end);
  KDL::Jacobian J(chain.getNrOfJoints());
  KDL::ChainJntToJacSolver(chain).JntToJac(joints, J);
  PoseAndJointJacobian out;
  out.position = Eigen::Vector3d(end.p.x(), end.p.y(), end.p.z());
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.rotation(r, c) = end.M(r, c);
  out.joint_jacobian = J.data;
  return out;
}

Eigen::MatrixXd kdl_finite_difference_identification_jacobian(const Eigen::VectorXd& q) {
  const Puma560Inputs& in = puma560_reduced_inputs();
  KdlReducedChain chain(in.model, in.parameters);
  KDL::JntArray joints(static_cast<unsigned>(q.size()));
  joints.data = q;
  Eigen::Matrix<double, 3, 25> J;
  chain.identification_jacobian(joints, kdl_fd_step, J);
  return J;
}

}  // namespace kinsynth::bench
