#include "ceres_identification.hpp"

#include <array>
#include <memory>

#include <benchmark/benchmark.h>
#include <ceres/ceres.h>

#include "identification_experiments.hpp"

namespace kinsynth::bench {
namespace {

// r = g(q, Pi) - phi: Ceres minimises (1/2) sum |r|^2, the runtime
// sum |phi - g|^2, so both have the same minimiser.
template <class K>
struct PositionResidual {
  std::array<double, K::dof> q;
  std::array<double, K::measurement_size> measured;

  // The generated code is templated on the scalar, so Ceres' Jets run
  // through the same straight-line arithmetic as double: the fewest
  // operations an autodiff cost can have for this model.
  template <class T>
  bool operator()(const T* const params, T* residual) const {
    T joints[K::dof];
    for (int j = 0; j < K::dof; ++j) joints[j] = T(q[static_cast<std::size_t>(j)]);
    T g[K::measurement_size];
    K::template measure<T>(joints, params, g, static_cast<T*>(nullptr));
    for (int r = 0; r < K::measurement_size; ++r) residual[r] = g[r] - T(measured[static_cast<std::size_t>(r)]);
    return true;
  }
};

// The parameter-only part of the generated code (trigonometry of the
// parameter angles, the frame before the first joint) once per evaluation
// point, as the runtime does it once per iteration: Ceres copies the point
// into the parameter block before calling back.
template <class K>
class PrepareAtEachPoint final : public ceres::EvaluationCallback {
 public:
  explicit PrepareAtEachPoint(const double* params) : params_(params), prepared_(K::prepare(params)) {}
  void PrepareForEvaluation(bool, bool new_evaluation_point) override {
    if (new_evaluation_point) prepared_ = K::prepare(params_);
  }
  const typename K::template Prepared<double>& prepared() const { return prepared_; }

 private:
  const double* params_;
  typename K::template Prepared<double> prepared_;
};

// The generated analytic identification Jacobian; Ceres' Jacobian block is
// row-major, the generated layout.
template <class K>
class GeneratedPositionCost final : public ceres::SizedCostFunction<K::measurement_size, K::parameter_count> {
 public:
  GeneratedPositionCost(const PositionResidual<K>& data, const PrepareAtEachPoint<K>& prepared)
      : data_(data), prepared_(prepared) {}
  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    double* J = jacobians != nullptr ? jacobians[0] : nullptr;
    K::measure(data_.q.data(), prepared_.prepared(), residuals, J);
    for (int r = 0; r < K::measurement_size; ++r) residuals[r] -= data_.measured[static_cast<std::size_t>(r)];
    return true;
  }

 private:
  PositionResidual<K> data_;
  const PrepareAtEachPoint<K>& prepared_;
};

enum class Derivatives { AutoDiff, Generated };

// One problem, built once; Solve() restarts it from the experiment's start.
template <class K>
class CeresIdentification {
 public:
  CeresIdentification(const IdentificationExperiment<K>& e, Derivatives derivatives) : e_(e) {
    params_ = e.start;
    ceres::Problem::Options problem_options;
    if (derivatives == Derivatives::Generated) {
      prepare_ = std::make_unique<PrepareAtEachPoint<K>>(params_.data());
      problem_options.evaluation_callback = prepare_.get();
    }
    problem_ = std::make_unique<ceres::Problem>(problem_options);
    for (Eigen::Index i = 0; i < e.q.cols(); ++i) {
      PositionResidual<K> data;
      for (int j = 0; j < K::dof; ++j) data.q[static_cast<std::size_t>(j)] = e.q(j, i);
      for (int r = 0; r < K::measurement_size; ++r) data.measured[static_cast<std::size_t>(r)] = e.g(r, i);
      ceres::CostFunction* cost =
          derivatives == Derivatives::AutoDiff
              ? static_cast<ceres::CostFunction*>(
                    new ceres::AutoDiffCostFunction<PositionResidual<K>, K::measurement_size, K::parameter_count>(
                        new PositionResidual<K>(data)))
              : new GeneratedPositionCost<K>(data, *prepare_);
      problem_->AddResidualBlock(cost, nullptr, params_.data());
    }
    // Levenberg-Marquardt (Ceres' default) on the dense normal equations,
    // one thread, silent. The stop tolerances are Ceres' defaults: they stop
    // at the runtime's estimate within a thousandth of a standard deviation
    // (runtime_bench.cpp checks 1 %), so tighter ones would only add
    // iterations.
    options_.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    options_.num_threads = 1;
    options_.logging_type = ceres::SILENT;
    options_.minimizer_progress_to_stdout = false;
    options_.max_num_iterations = 100;
  }

  CeresOutcome solve() {
    params_ = e_.start;
    ceres::Solver::Summary summary;
    ceres::Solve(options_, problem_.get(), &summary);
    CeresOutcome out;
    out.estimate = params_;
    out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.report = summary.BriefReport();
    return out;
  }

 private:
  const IdentificationExperiment<K>& e_;
  Eigen::Matrix<double, K::parameter_count, 1> params_;
  std::unique_ptr<PrepareAtEachPoint<K>> prepare_;
  std::unique_ptr<ceres::Problem> problem_;
  ceres::Solver::Options options_;
};

void BM_Ceres_AutoDiff_Puma560(benchmark::State& state) {
  CeresIdentification<PumaKinematics> solver(puma_experiment(), Derivatives::AutoDiff);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve());
}
BENCHMARK(BM_Ceres_AutoDiff_Puma560)->Unit(benchmark::kMillisecond);

void BM_Ceres_GeneratedJacobian_Puma560(benchmark::State& state) {
  CeresIdentification<PumaKinematics> solver(puma_experiment(), Derivatives::Generated);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve());
}
BENCHMARK(BM_Ceres_GeneratedJacobian_Puma560)->Unit(benchmark::kMillisecond);

void BM_Ceres_AutoDiff_Ur5Relative(benchmark::State& state) {
  CeresIdentification<Ur5RelativeKinematics> solver(ur5_relative_experiment(), Derivatives::AutoDiff);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve());
}
BENCHMARK(BM_Ceres_AutoDiff_Ur5Relative)->Unit(benchmark::kMillisecond);

}  // namespace

bool ceres_available() { return true; }

std::optional<CeresOutcome> ceres_puma_autodiff() {
  return CeresIdentification<PumaKinematics>(puma_experiment(), Derivatives::AutoDiff).solve();
}
std::optional<CeresOutcome> ceres_puma_generated_jacobian() {
  return CeresIdentification<PumaKinematics>(puma_experiment(), Derivatives::Generated).solve();
}
std::optional<CeresOutcome> ceres_ur5_relative_autodiff() {
  return CeresIdentification<Ur5RelativeKinematics>(ur5_relative_experiment(), Derivatives::AutoDiff).solve();
}

}  // namespace kinsynth::bench
