// bench_puma560: the generated PUMA-560 code against KDL, kinsynth's generic
// numeric chain and finite differences, with the speed-up ratios of this run.
// Every implementation is first checked against the generic chain, so that
// no ratio is reported for code that computes something else.
#include <cstdio>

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
    ok = agrees("generated batch FK + joint Jacobian", generic, batch_poses[c]) && ok;
    ok = agrees("generated nominal-geometry FK + joint Jacobian", generic, generated_nominal_pose_and_jacobian(q)) &&
         ok;
    if (kdl_available()) ok = agrees("KDL FK + joint Jacobian", generic, kdl_pose_and_jacobian(q)) && ok;
    const Eigen::MatrixXd J = generic_identification_jacobian(q);
    ok = agrees("finite-difference identification Jacobian", J, finite_difference_identification_jacobian(q)) && ok;
    ok = agrees("generated identification Jacobian", J, generated_identification_jacobian(q)) && ok;
    ok = agrees("generated batch identification Jacobian", J, batch_jacobians[c]) && ok;
  }
  return ok;
}

}  // namespace
}  // namespace kinsynth::bench

int main(int argc, char** argv) {
  using kinsynth::bench::SpeedupTarget;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!kinsynth::bench::all_implementations_agree()) return 1;

  // The targets of the code generator's issue for the PUMA-560.
  kinsynth::bench::RatioReporter reporter({
      {"FK + joint Jacobian: KDL / generated", "BM_KDL_FkAndJointJacobian", "BM_Generated_FkAndJointJacobian", 25},
      {"FK + joint Jacobian: KDL / generated combined", "BM_KDL_FkAndJointJacobian",
       "BM_Generated_PoseAndJointJacobian", 25},
      {"FK + joint Jacobian: KDL / generated batch", "BM_KDL_FkAndJointJacobian",
       "BM_Generated_PoseAndJointJacobianBatch", 25},
      {"FK + joint Jacobian: KDL / generated nominal geometry", "BM_KDL_FkAndJointJacobian",
       "BM_GeneratedNominal_PoseAndJointJacobian", 25},
      {"FK + joint Jacobian: KDL / generated nominal geometry batch", "BM_KDL_FkAndJointJacobian",
       "BM_GeneratedNominal_PoseAndJointJacobianBatch", 25},
      {"FK + joint Jacobian: generic chain / generated", "BM_Generic_FkAndJointJacobian",
       "BM_Generated_FkAndJointJacobian", 2},
      {"FK + joint Jacobian: generic chain / generated batch", "BM_Generic_FkAndJointJacobian",
       "BM_Generated_PoseAndJointJacobianBatch", 2},
      {"identification Jacobian: finite differences / generated", "BM_FiniteDifference_IdentificationJacobian",
       "BM_Generated_IdentificationJacobian", 100},
      {"identification Jacobian: finite differences / generated batch",
       "BM_FiniteDifference_IdentificationJacobian", "BM_Generated_IdentificationJacobianBatch", 100},
      {"identification Jacobian: generic analytic / generated", "BM_GenericAnalytic_IdentificationJacobian",
       "BM_Generated_IdentificationJacobian", 1},
  });
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  // Targets are reported, not enforced: timings on a shared machine are
  // evidence for the note, not a pass/fail test.
  return 0;
}
