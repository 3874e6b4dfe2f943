// The runtime evaluates the normal equations through the generated code's
// prepared batch path (prepare once, measure_batch 8 poses at a time, the
// joints' polynomial sines and cosines). The reference here is the plain
// sum over the single-pose `measure` with unprepared parameters and the
// library's sin/cos: sum w_i J_i^T J_i, sum w_i J_i^T r_i and sum rho_i.
// The two differ only by rounding: the polynomial sine and cosine are
// within 2 ulp of the library's, and the sums are taken in another order,
// so entries agree to a few hundred ulp of the largest entry; 1e-12
// relative leaves room for that and fails on any wrong row, weight or pose.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <random>

#include <Eigen/QR>

#include "kinsynth/runtime/runtime.hpp"
#include "generated/puma560_pose.hpp"     // checked in
#include "puma560_position.hpp"  // generated at build time (runtime_puma560_model)
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

template <class K>
struct Reference {
  runtime::ParameterMatrix<K> JtJ = runtime::ParameterMatrix<K>::Zero();
  runtime::ParameterVector<K> Jtr = runtime::ParameterVector<K>::Zero();
  double cost = 0.0;
};

template <class K>
Reference<K> single_pose_sums(const runtime::JointSamples<K>& q, const runtime::MeasurementSamples<K>& g,
                              const runtime::ParameterVector<K>& params, const runtime::RobustLoss& loss) {
  constexpr int m = K::measurement_size;
  Reference<K> ref;
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    Eigen::Matrix<double, m, 1> predicted, residual;
    Eigen::Matrix<double, m, K::parameter_count, Eigen::RowMajor> J;
    K::measure(q.col(i).data(), params.data(), predicted.data(), J.data());
    const Eigen::Matrix<double, m, 1> measured = g.col(i);
    runtime::measurement_residual(measured, predicted, residual);
    const runtime::LossValue value = loss(residual.squaredNorm());
    ref.cost += value.rho;
    ref.JtJ += value.weight * J.transpose() * J;
    ref.Jtr += value.weight * J.transpose() * residual;
  }
  return ref;
}

template <class A, class B>
double relative_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Measurements at perturbed parameters, a few of them gross outliers so
// that a robust loss gives them weights well below 1; evaluated at the
// nominal parameters, over a count that leaves a partial last batch.
template <class K>
void check_batch_equals_single_pose(const runtime::RobustLoss& loss) {
  std::mt19937 rng(1711);
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  std::uniform_real_distribution<double> error(-2e-3, 2e-3);
  for (int i = 0; i < K::parameter_count; ++i) truth[i] += error(rng);
  const int count = 43;
  const auto q = testing::random_configurations<K>(count, 2.5, rng);
  auto g = testing::simulate<K>(q, truth, 1e-5, rng);
  for (int i : {3, 20, 41}) g(0, i) += 0.05;
  const runtime::ParameterVector<K> at = testing::nominal<K>();
  const Reference<K> ref = single_pose_sums<K>(q, g, at, loss);

  auto ws = std::make_unique<runtime::IdentificationWorkspace<K>>();
  runtime::ParameterMatrix<K> JtJ;
  runtime::ParameterVector<K> Jtr;
  const double cost = runtime::evaluate_normal_equations<K>(q, g, at, loss, *ws, &JtJ, &Jtr);
  CHECK(relative_difference(JtJ, ref.JtJ) < 1e-12);
  CHECK(relative_difference(Jtr, ref.Jtr) < 1e-12);
  CHECK(cost == doctest::Approx(ref.cost).epsilon(1e-12));
  CHECK(runtime::evaluate_normal_equations<K>(q, g, at, loss, *ws, nullptr, nullptr) ==
        doctest::Approx(ref.cost).epsilon(1e-12));

  // The same from joint values whose columns are not contiguous (rows of a
  // taller matrix): the batch is copied, the sums are unchanged.
  Eigen::Matrix<double, K::dof + 2, Eigen::Dynamic> taller(K::dof + 2, count);
  taller.setConstant(1e300);
  taller.template topRows<K::dof>() = q;
  const Eigen::Ref<const runtime::JointSamples<K>> strided = taller.template topRows<K::dof>();
  REQUIRE(strided.outerStride() == K::dof + 2);
  runtime::ParameterMatrix<K> JtJ_strided;
  runtime::ParameterVector<K> Jtr_strided;
  runtime::evaluate_normal_equations<K>(strided, g, at, loss, *ws, &JtJ_strided, &Jtr_strided);
  CHECK(JtJ_strided == JtJ);
  CHECK(Jtr_strided == Jtr);

  // The information factor: R^T R = J^T W J.
  runtime::ParameterMatrix<K> R;
  runtime::evaluate_information_factor<K>(q, g, at, loss, *ws, R);
  CHECK(relative_difference(R.transpose() * R, ref.JtJ) < 1e-12);
}

TEST_CASE("the batch path gives the normal equations of the single-pose path, to rounding") {
  using Position = generated::puma560_position::Kinematics;
  using Pose = generated::puma560_pose::Kinematics;
  static_assert(runtime::PreparedBatchKinematics<Position> && runtime::PreparedBatchKinematics<Pose>);
  const runtime::RobustLoss squared;
  const runtime::RobustLoss huber{runtime::LossKind::Huber, 1e-3};
  const runtime::RobustLoss cauchy{runtime::LossKind::Cauchy, 1e-3};
  SUBCASE("position, squared loss") { check_batch_equals_single_pose<Position>(squared); }
  SUBCASE("position, Huber loss") { check_batch_equals_single_pose<Position>(huber); }
  SUBCASE("pose, squared loss") { check_batch_equals_single_pose<Pose>(squared); }
  SUBCASE("pose, Cauchy loss") { check_batch_equals_single_pose<Pose>(cauchy); }
}

// The whole identification against a second method written out here:
// Gauss-Newton steps solved by a QR of the stacked Jacobian (single-pose
// `measure`, the library's sin/cos), iterated to rounding, and the
// covariance s^2 R^-1 R^-T from that QR. The runtime sums J^T J instead and
// stops once the Gauss-Newton step is below 1e-3 standard deviations.
TEST_CASE("identification: the estimate and covariance equal those of a QR solve of the stacked Jacobian") {
  using K = generated::puma560_position::Kinematics;
  constexpr int p = K::parameter_count;
  std::mt19937 rng(1712);
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  std::uniform_real_distribution<double> error(-1e-3, 1e-3);
  for (int i = 0; i < p; ++i) truth[i] += error(rng);
  const int count = 300;
  const auto q = testing::random_configurations<K>(count, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 5e-5, rng);

  auto ws = std::make_unique<runtime::IdentificationWorkspace<K>>();
  runtime::ParameterVector<K> estimate = testing::nominal<K>();
  const runtime::IdentificationSummary summary = runtime::identify_parameters<K>(q, g, estimate, *ws);
  REQUIRE_MESSAGE(summary.converged(), summary.message());

  const Eigen::Index rows = 3 * count;
  Eigen::MatrixXd J(rows, p);
  Eigen::VectorXd r(rows);
  runtime::ParameterVector<K> reference = testing::nominal<K>();
  const auto stack = [&](const runtime::ParameterVector<K>& at) {
    for (Eigen::Index i = 0; i < count; ++i) {
      Eigen::Matrix<double, 3, 1> predicted;
      Eigen::Matrix<double, 3, p, Eigen::RowMajor> Ji;
      K::measure(q.col(i).data(), at.data(), predicted.data(), Ji.data());
      J.middleRows(3 * i, 3) = Ji;
      r.segment(3 * i, 3) = g.col(i) - predicted;
    }
  };
  for (int iteration = 0; iteration < 30; ++iteration) {
    stack(reference);
    const Eigen::VectorXd step = J.colPivHouseholderQr().solve(r);
    reference += step;
    if (step.cwiseAbs().maxCoeff() < 1e-13) break;
  }
  stack(reference);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
  const Eigen::MatrixXd R = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd R_inverse = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const double s2 = r.squaredNorm() / static_cast<double>(rows - p);
  const Eigen::MatrixXd covariance = s2 * R_inverse * R_inverse.transpose();

  // The estimate within the stop rule's 1e-3 standard deviations (twice,
  // for the reference's own rounding); the covariance within the 1e-4
  // relative the normal equations are allowed (covariance.hpp), per entry
  // against the standard deviations it combines; s to the same.
  const runtime::ParameterMatrix<K>& cov = ws->solver.covariance;
  for (int i = 0; i < p; ++i) {
    INFO("parameter " << i);
    CHECK(std::abs(estimate[i] - reference[i]) <= 2e-3 * std::sqrt(covariance(i, i)));
    for (int j = 0; j < p; ++j)
      CHECK(std::abs(cov(i, j) - covariance(i, j)) <=
            runtime::information_relative_tolerance * std::sqrt(covariance(i, i) * covariance(j, j)));
  }
  CHECK(summary.residual_sigma == doctest::Approx(std::sqrt(s2)).epsilon(runtime::information_relative_tolerance));
}

}  // namespace
}  // namespace kinsynth
