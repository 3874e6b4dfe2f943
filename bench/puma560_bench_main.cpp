// bench_puma560: the generated PUMA-560 code against KDL, kinsynth's generic
// numeric chain and finite differences, with the speed-up ratios of this run.
// Every implementation is first checked against the generic chain, so that
// no ratio is reported for code that computes something else.
#include <cstdio>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "puma560_inputs.hpp"
#include "ratio_reporter.hpp"
#include "reference_evaluations.hpp"

namespace kinsynth::bench {
namespace {

// 1e-9: the implementations are exact up to rounding (~1e-15 on values of
// order 1), except finite differences, whose error with a 1e-6 step is
// ~1e-10 (see generic_benchmarks.cpp).
constexpr double agreement_tolerance = 1e-9;

bool agrees(const char* what, const Eigen::MatrixXd& expected, const Eigen::MatrixXd& actual) {
  if (expected.rows() != actual.rows() || expected.cols() != actual.cols()) {
    std::fprintf(stderr, "bench_puma560: %s is %ldx%ld, the generic chain's %ldx%ld\n", what,
                 static_cast<long>(actual.rows()), static_cast<long>(actual.cols()),
                 static_cast<long>(expected.rows()), static_cast<long>(expected.cols()));
    return false;
  }
  const double deviation = (expected - actual).cwiseAbs().maxCoeff();
  if (deviation < agreement_tolerance) return true;
  std::fprintf(stderr, "bench_puma560: %s differs from the generic chain by %.3g (tolerance %.0e)\n", what,
               deviation, agreement_tolerance);
  return false;
}

bool agrees(const char* what, const PoseAndJointJacobian& expected, const PoseAndJointJacobian& actual) {
  return agrees(what, expected.position, actual.position) && agrees(what, expected.rotation, actual.rotation) &&
         agrees(what, expected.joint_jacobian, actual.joint_jacobian);
}

bool agrees(const char* what, const Eigen::Vector3d& expected, const Eigen::Vector3d& actual) {
  return agrees(what, Eigen::MatrixXd(expected), Eigen::MatrixXd(actual));
}

// 19 configurations: more than two blocks of the batch code's 8 poses and a
// partial block, so the batch remainder path is checked too.
bool all_implementations_agree() {
  const std::vector<Eigen::VectorXd> qs(puma560_dh_inputs().configurations.begin(),
                                        puma560_dh_inputs().configurations.begin() + 19);
  const std::vector<PoseAndJointJacobian> batch_poses = generated_batch_pose_and_jacobian(qs);
  const std::vector<Eigen::MatrixXd> batch_jacobians = generated_batch_identification_jacobian(qs);
  bool ok = true;
  for (std::size_t c = 0; c < qs.size(); ++c) {
    const Eigen::VectorXd& q = qs[c];
    const PoseAndJointJacobian generic = generic_pose_and_jacobian(q);
    ok = agrees("generated FK + joint Jacobian", generic, generated_pose_and_jacobian(q)) && ok;
    ok = agrees("generated FK + joint Jacobian, prepared", generic, generated_prepared_pose_and_jacobian(q)) && ok;
    ok = agrees("generated batch FK + joint Jacobian", generic, batch_poses[c]) && ok;
    ok = agrees("generated nominal-geometry FK + joint Jacobian", generic, generated_nominal_pose_and_jacobian(q)) &&
         ok;
    ok = agrees("lean chain FK + joint Jacobian", generic, lean_pose_and_jacobian(q)) && ok;
    if (kdl_available()) ok = agrees("KDL FK + joint Jacobian", generic, kdl_pose_and_jacobian(q)) && ok;
    const Eigen::MatrixXd J = generic_identification_jacobian(q);
    ok = agrees("finite-difference identification Jacobian", J, finite_difference_identification_jacobian(q)) && ok;
    ok = agrees("generated identification Jacobian", J, generated_identification_jacobian(q)) && ok;
    ok = agrees("generated identification Jacobian, prepared", J, generated_prepared_identification_jacobian(q)) &&
         ok;
    ok = agrees("generated batch identification Jacobian", J, batch_jacobians[c]) && ok;
    Eigen::Vector3d lean_g;
    ok = agrees("lean chain identification Jacobian", J, lean_identification_jacobian(q, lean_g)) && ok;
    ok = agrees("lean chain reduced-model position", generic_reduced_position(q), lean_g) && ok;
    if (kdl_available())
      ok = agrees("KDL finite-difference identification Jacobian", J,
                  kdl_finite_difference_identification_jacobian(q)) &&
           ok;
  }
  return ok;
}

// Every generated function beside its floor (no target: the ratio says how
// far above the unavoidable work each one is).
std::vector<kinsynth::bench::SpeedupTarget> floor_rows() {
  std::vector<kinsynth::bench::SpeedupTarget> rows;
  for (const kinsynth::bench::DerivedTime& floor : generated_floors()) {
    const std::string function = floor.name.substr(std::string("floor of ").size());
    if (function == "BM_GeneratedPrepared_PoseAndJointJacobian") continue;  // has its target below
    rows.push_back({"floor: " + function.substr(3) + " / its floor", floor.name, function, 0, -1});
  }
  return rows;
}

}  // namespace
}  // namespace kinsynth::bench

int main(int argc, char** argv) {
  using kinsynth::bench::SpeedupTarget;
  kinsynth::bench::initialize_interleaved(argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!kinsynth::bench::all_implementations_agree()) return 1;

  // The targets for the generated code on the PUMA-560: with prepared
  // parameters against the lean hand-written chain, the floor and KDL; then
  // the earlier ones against the generic chain and finite differences, and
  // ratios without a target that show where the time goes.
  std::vector<SpeedupTarget> targets = {
      {"FK+J prepared: lean chain / generated", "BM_Lean_PoseAndJointJacobian",
       "BM_GeneratedPrepared_PoseAndJointJacobian", 1.5},
      {"FK+J prepared: generated / its floor", "floor of BM_GeneratedPrepared_PoseAndJointJacobian",
       "BM_GeneratedPrepared_PoseAndJointJacobian", 0, 1.3},
      {"FK+J prepared: KDL / generated", "BM_KDL_FkAndJointJacobian", "BM_GeneratedPrepared_PoseAndJointJacobian",
       15},
      {"FK+J batch prepared: lean chain pose by pose / generated batch", "BM_Lean_PoseAndJointJacobianPoseByPose",
       "BM_GeneratedPrepared_PoseAndJointJacobianBatch", 2},
      {"FK+J batch prepared: KDL / generated batch", "BM_KDL_FkAndJointJacobian",
       "BM_GeneratedPrepared_PoseAndJointJacobianBatch", 40},
      {"identification J prepared: lean analytic / generated measure", "BM_Lean_IdentificationJacobian",
       "BM_GeneratedPrepared_IdentificationJacobian", 2},
      {"identification J prepared: KDL central differences / generated", "BM_KDLFiniteDifference_IdentificationJacobian",
       "BM_GeneratedPrepared_IdentificationJacobian", 150},
      {"FK+J: generic chain / generated (two calls)", "BM_Generic_FkAndJointJacobian",
       "BM_Generated_FkAndJointJacobian", 2},
      {"identification J: generic central differences / generated", "BM_FiniteDifference_IdentificationJacobian",
       "BM_Generated_IdentificationJacobian", 100},
      {"FK prepared: lean chain / generated", "BM_Lean_ForwardKinematics", "BM_GeneratedPrepared_ForwardKinematics",
       0},
      {"FK+J unprepared: lean chain / generated combined", "BM_Lean_PoseAndJointJacobian",
       "BM_Generated_PoseAndJointJacobian", 0},
      {"FK+J batch unprepared: lean chain pose by pose / generated batch", "BM_Lean_PoseAndJointJacobianPoseByPose",
       "BM_Generated_PoseAndJointJacobianBatch", 0},
      {"FK+J: KDL / generated nominal geometry", "BM_KDL_FkAndJointJacobian",
       "BM_GeneratedNominal_PoseAndJointJacobian", 0},
      {"FK+J: KDL / generated nominal geometry batch", "BM_KDL_FkAndJointJacobian",
       "BM_GeneratedNominal_PoseAndJointJacobianBatch", 0},
      {"identification J unprepared: lean analytic / generated measure", "BM_Lean_IdentificationJacobian",
       "BM_Generated_IdentificationJacobian", 0},
      {"identification J batch prepared: lean pose by pose / generated batch",
       "BM_Lean_IdentificationJacobianPoseByPose", "BM_GeneratedPrepared_IdentificationJacobianBatch", 0},
      {"identification J: generic analytic / generated", "BM_GenericAnalytic_IdentificationJacobian",
       "BM_Generated_IdentificationJacobian", 0},
  };
  for (const SpeedupTarget& row : kinsynth::bench::floor_rows()) targets.push_back(row);
  kinsynth::bench::RatioReporter reporter(targets, kinsynth::bench::generated_floors());
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  // Targets are reported, not enforced: timings on a shared machine are
  // evidence for the note, not a pass/fail test.
  return 0;
}
