// The generated PUMA-560 code (kinsynth_add_model at build time, position
// measurement): forward kinematics + joint Jacobian of the DH model, and the
// identification Jacobian of the reduced model's tool position with respect
// to its 25 free parameters; one pose per call, and the batch entry points
// that vectorise the joint sines and cosines across poses.
#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <vector>

#include "puma560_dh_position.hpp"
#include "puma560_inputs.hpp"
#include "puma560_nominal_position.hpp"
#include "puma560_reduced_position.hpp"
#include "reference_evaluations.hpp"

namespace kinsynth::bench {
namespace {

namespace dh = kinsynth::generated::puma560_dh_position;
namespace nominal = kinsynth::generated::puma560_nominal_position;
namespace reduced = kinsynth::generated::puma560_reduced_position;
static_assert(dh::dof == reduced::dof && dh::dof == nominal::dof);
static_assert(nominal::parameter_count == 0, "puma560_nominal.kin fixes every parameter");
constexpr int dof = dh::dof;
using JointArray = std::array<double, dof>;

JointArray as_array(const Eigen::VectorXd& q) {
  JointArray a{};
  for (int j = 0; j < dof; ++j) a[static_cast<std::size_t>(j)] = q[j];
  return a;
}

// The generated code takes plain arrays; converting the pool once keeps the
// conversion out of the timed loop, as it would be in a controller.
std::vector<JointArray> generated_configurations() {
  std::vector<JointArray> out;
  for (const Eigen::VectorXd& q : puma560_dh_inputs().configurations) out.push_back(as_array(q));
  return out;
}

void BM_Generated_FkAndJointJacobian(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  const double* params = puma560_dh_inputs().free_parameters.data();
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    dh::forward_kinematics(configurations[c].data(), params, rotation.data(), position.data());
    dh::joint_jacobian(configurations[c].data(), params, J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Generated_FkAndJointJacobian);

void BM_Generated_IdentificationJacobian(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  const double* params = puma560_reduced_inputs().free_parameters.data();
  std::array<double, reduced::measurement_size> g{};
  std::array<double, reduced::measurement_size * reduced::parameter_count> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    reduced::measure(configurations[c].data(), params, g.data(), J.data());
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Generated_IdentificationJacobian);

void BM_Generated_PoseAndJointJacobian(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  const double* params = puma560_dh_inputs().free_parameters.data();
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    dh::pose_and_joint_jacobian(configurations[c].data(), params, rotation.data(), position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_Generated_PoseAndJointJacobian);

// The nominal geometry folded into constants: what KDL computes.
void BM_GeneratedNominal_PoseAndJointJacobian(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    nominal::pose_and_joint_jacobian(configurations[c].data(), nominal::model_parameters.data(), rotation.data(),
                                     position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_GeneratedNominal_PoseAndJointJacobian);

// One call evaluates the whole pool; the "poses" counter lets the ratio
// report divide the time of a call into the time of a pose.
void BM_Generated_PoseAndJointJacobianBatch(benchmark::State& state) {
  const std::vector<double> q = packed_configurations();
  const double* params = puma560_dh_inputs().free_parameters.data();
  constexpr int count = static_cast<int>(configuration_count);
  std::vector<double> rotation(9 * configuration_count), position(3 * configuration_count),
      J(6 * dof * configuration_count);
  for (auto _ : state) {
    dh::pose_and_joint_jacobian_batch(count, q.data(), params, rotation.data(), position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = count;
}
BENCHMARK(BM_Generated_PoseAndJointJacobianBatch);

void BM_GeneratedNominal_PoseAndJointJacobianBatch(benchmark::State& state) {
  const std::vector<double> q = packed_configurations();
  constexpr int count = static_cast<int>(configuration_count);
  std::vector<double> rotation(9 * configuration_count), position(3 * configuration_count),
      J(6 * dof * configuration_count);
  for (auto _ : state) {
    nominal::pose_and_joint_jacobian_batch(count, q.data(), nominal::model_parameters.data(), rotation.data(),
                                           position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = count;
}
BENCHMARK(BM_GeneratedNominal_PoseAndJointJacobianBatch);

void BM_Generated_IdentificationJacobianBatch(benchmark::State& state) {
  const std::vector<double> q = packed_configurations();
  const double* params = puma560_reduced_inputs().free_parameters.data();
  constexpr int count = static_cast<int>(configuration_count);
  std::vector<double> g(reduced::measurement_size * configuration_count),
      J(reduced::measurement_size * reduced::parameter_count * configuration_count);
  for (auto _ : state) {
    reduced::measure_batch(count, q.data(), params, g.data(), J.data());
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = count;
}
BENCHMARK(BM_Generated_IdentificationJacobianBatch);

// With prepared parameters: the parameter-only work (trigonometry of the
// parameter angles, the frame before the first joint) done once outside the
// timed loop, as an identification does it once per iteration and a
// controller once for ever; the per-pose calls do the joints' part.
void BM_GeneratedPrepared_ForwardKinematics(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  const dh::Prepared<double> prep = dh::prepare(puma560_dh_inputs().free_parameters.data());
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::size_t c = 0;
  for (auto _ : state) {
    dh::forward_kinematics(configurations[c].data(), prep, rotation.data(), position.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_GeneratedPrepared_ForwardKinematics);

void BM_GeneratedPrepared_PoseAndJointJacobian(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  const dh::Prepared<double> prep = dh::prepare(puma560_dh_inputs().free_parameters.data());
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    dh::pose_and_joint_jacobian(configurations[c].data(), prep, rotation.data(), position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_GeneratedPrepared_PoseAndJointJacobian);

void BM_GeneratedPrepared_PoseAndJointJacobianBatch(benchmark::State& state) {
  const std::vector<double> q = packed_configurations();
  const dh::Prepared<double> prep = dh::prepare(puma560_dh_inputs().free_parameters.data());
  constexpr int count = static_cast<int>(configuration_count);
  std::vector<double> rotation(9 * configuration_count), position(3 * configuration_count),
      J(6 * dof * configuration_count);
  for (auto _ : state) {
    dh::pose_and_joint_jacobian_batch(count, q.data(), prep, rotation.data(), position.data(), J.data());
    benchmark::DoNotOptimize(rotation.data());
    benchmark::DoNotOptimize(position.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = count;
}
BENCHMARK(BM_GeneratedPrepared_PoseAndJointJacobianBatch);

void BM_GeneratedPrepared_IdentificationJacobian(benchmark::State& state) {
  const std::vector<JointArray> configurations = generated_configurations();
  const reduced::Prepared<double> prep = reduced::prepare(puma560_reduced_inputs().free_parameters.data());
  std::array<double, reduced::measurement_size> g{};
  std::array<double, reduced::measurement_size * reduced::parameter_count> J{};
  std::size_t c = 0;
  for (auto _ : state) {
    reduced::measure(configurations[c].data(), prep, g.data(), J.data());
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    c = next_configuration(c);
  }
}
BENCHMARK(BM_GeneratedPrepared_IdentificationJacobian);

void BM_GeneratedPrepared_IdentificationJacobianBatch(benchmark::State& state) {
  const std::vector<double> q = packed_configurations();
  const reduced::Prepared<double> prep = reduced::prepare(puma560_reduced_inputs().free_parameters.data());
  constexpr int count = static_cast<int>(configuration_count);
  std::vector<double> g(reduced::measurement_size * configuration_count),
      J(reduced::measurement_size * reduced::parameter_count * configuration_count);
  for (auto _ : state) {
    reduced::measure_batch(count, q.data(), prep, g.data(), J.data());
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = count;
}
BENCHMARK(BM_GeneratedPrepared_IdentificationJacobianBatch);

// A function's floor: its joints' sincos (a count of sines and cosines, two
// per sincos) and its multiplications and additions at the costs measured
// in floor_benchmarks.cpp (library calls and scalar flops for one pose) or
// floor_batch_benchmarks.cpp (the polynomial and vectorised flops).
DerivedTime floor_of(const char* benchmark, support::OperationCount cost, bool batch) {
  return {std::string("floor of ") + benchmark,
          {{batch ? "BM_Floor_BatchSinCos" : "BM_Floor_SinCos", cost.sin_cos / 2.0},
           {batch ? "BM_Floor_BatchFlop" : "BM_Floor_Flop", cost.multiplications + cost.additions}}};
}

support::OperationCount operator+(support::OperationCount a, support::OperationCount b) {
  return {a.sin_cos + b.sin_cos, a.multiplications + b.multiplications, a.additions + b.additions};
}

}  // namespace

std::vector<DerivedTime> generated_floors() {
  return {
      // joint_jacobian costs as pose_and_joint_jacobian (the header says so).
      floor_of("BM_Generated_FkAndJointJacobian", dh::forward_kinematics_cost + dh::pose_and_joint_jacobian_cost,
               false),
      floor_of("BM_Generated_PoseAndJointJacobian", dh::pose_and_joint_jacobian_cost, false),
      floor_of("BM_GeneratedPrepared_ForwardKinematics", dh::forward_kinematics_cost, false),
      floor_of("BM_GeneratedPrepared_PoseAndJointJacobian", dh::pose_and_joint_jacobian_cost, false),
      floor_of("BM_Generated_PoseAndJointJacobianBatch", dh::pose_and_joint_jacobian_batch_cost, true),
      floor_of("BM_GeneratedPrepared_PoseAndJointJacobianBatch", dh::pose_and_joint_jacobian_batch_cost, true),
      floor_of("BM_GeneratedNominal_PoseAndJointJacobian", nominal::pose_and_joint_jacobian_cost, false),
      floor_of("BM_GeneratedNominal_PoseAndJointJacobianBatch", nominal::pose_and_joint_jacobian_batch_cost, true),
      floor_of("BM_Generated_IdentificationJacobian", reduced::measure_cost, false),
      floor_of("BM_GeneratedPrepared_IdentificationJacobian", reduced::measure_cost, false),
      floor_of("BM_Generated_IdentificationJacobianBatch", reduced::measure_batch_cost, true),
      floor_of("BM_GeneratedPrepared_IdentificationJacobianBatch", reduced::measure_batch_cost, true),
  };
}

std::vector<PoseAndJointJacobian> generated_batch_pose_and_jacobian(const std::vector<Eigen::VectorXd>& qs) {
  std::vector<double> q;
  for (const Eigen::VectorXd& one : qs) {
    const JointArray a = as_array(one);
    q.insert(q.end(), a.begin(), a.end());
  }
  const std::size_t n = qs.size();
  std::vector<double> rotation(9 * n), position(3 * n), J(6 * dof * n);
  dh::pose_and_joint_jacobian_batch(static_cast<int>(n), q.data(), dh::model_parameters.data(), rotation.data(),
                                    position.data(), J.data());
  std::vector<PoseAndJointJacobian> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].position = Eigen::Map<const Eigen::Vector3d>(position.data() + 3 * i);
    out[i].rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data() + 9 * i);
    out[i].joint_jacobian = Eigen::Map<const Eigen::Matrix<double, 6, dof, Eigen::RowMajor>>(J.data() + 6 * dof * i);
  }
  return out;
}

std::vector<Eigen::MatrixXd> generated_batch_identification_jacobian(const std::vector<Eigen::VectorXd>& qs) {
  std::vector<double> q;
  for (const Eigen::VectorXd& one : qs) {
    const JointArray a = as_array(one);
    q.insert(q.end(), a.begin(), a.end());
  }
  constexpr std::size_t size = reduced::measurement_size * reduced::parameter_count;
  std::vector<double> J(size * qs.size());
  reduced::measure_batch(static_cast<int>(qs.size()), q.data(), puma560_reduced_inputs().free_parameters.data(),
                         static_cast<double*>(nullptr), J.data());
  std::vector<Eigen::MatrixXd> out;
  for (std::size_t i = 0; i < qs.size(); ++i)
    out.push_back(
        Eigen::Map<const Eigen::Matrix<double, reduced::measurement_size, reduced::parameter_count, Eigen::RowMajor>>(
            J.data() + size * i));
  return out;
}

PoseAndJointJacobian generated_pose_and_jacobian(const Eigen::VectorXd& q) {
  const JointArray joints = as_array(q);
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  dh::forward_kinematics(joints.data(), dh::model_parameters.data(), rotation.data(), position.data());
  dh::joint_jacobian(joints.data(), dh::model_parameters.data(), J.data());
  PoseAndJointJacobian out;
  out.position = Eigen::Map<const Eigen::Vector3d>(position.data());
  out.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data());
  out.joint_jacobian = Eigen::Map<const Eigen::Matrix<double, 6, dof, Eigen::RowMajor>>(J.data());
  return out;
}

PoseAndJointJacobian generated_prepared_pose_and_jacobian(const Eigen::VectorXd& q) {
  const JointArray joints = as_array(q);
  const dh::Prepared<double> prep = dh::prepare(dh::model_parameters.data());
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  dh::pose_and_joint_jacobian(joints.data(), prep, rotation.data(), position.data(), J.data());
  PoseAndJointJacobian out;
  out.position = Eigen::Map<const Eigen::Vector3d>(position.data());
  out.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data());
  out.joint_jacobian = Eigen::Map<const Eigen::Matrix<double, 6, dof, Eigen::RowMajor>>(J.data());
  return out;
}

Eigen::MatrixXd generated_prepared_identification_jacobian(const Eigen::VectorXd& q) {
  const JointArray joints = as_array(q);
  const reduced::Prepared<double> prep = reduced::prepare(puma560_reduced_inputs().free_parameters.data());
  std::array<double, reduced::measurement_size * reduced::parameter_count> J{};
  reduced::measure(joints.data(), prep, static_cast<double*>(nullptr), J.data());
  return Eigen::Map<
      const Eigen::Matrix<double, reduced::measurement_size, reduced::parameter_count, Eigen::RowMajor>>(J.data());
}

PoseAndJointJacobian generated_nominal_pose_and_jacobian(const Eigen::VectorXd& q) {
  const JointArray joints = as_array(q);
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  std::array<double, 6 * dof> J{};
  nominal::pose_and_joint_jacobian(joints.data(), nominal::model_parameters.data(), rotation.data(),
                                   position.data(), J.data());
  PoseAndJointJacobian out;
  out.position = Eigen::Map<const Eigen::Vector3d>(position.data());
  out.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotation.data());
  out.joint_jacobian = Eigen::Map<const Eigen::Matrix<double, 6, dof, Eigen::RowMajor>>(J.data());
  return out;
}

Eigen::MatrixXd generated_identification_jacobian(const Eigen::VectorXd& q) {
  const JointArray joints = as_array(q);
  std::array<double, reduced::measurement_size * reduced::parameter_count> J{};
  reduced::measure(joints.data(), puma560_reduced_inputs().free_parameters.data(), static_cast<double*>(nullptr),
                   J.data());
  return Eigen::Map<
      const Eigen::Matrix<double, reduced::measurement_size, reduced::parameter_count, Eigen::RowMajor>>(J.data());
}

}  // namespace kinsynth::bench
