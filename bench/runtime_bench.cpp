// bench_runtime: full identifications by runtime/ on the code `kinsynth
// generate` writes, against
//  - the generic numeric identification on the Model (generator/estimation),
//    PUMA-560 reduced position model (25 parameters), 100 positions;
//  - Ceres (ceres_identification.cpp), 1000 positions: the PUMA-560 with
//    automatic differentiation and with the generated Jacobian, and a UR5
//    measured by a tracker at an unknown place (relative-position rig, 27
//    parameters) with automatic differentiation.
// Every pair starts from the same values and must reach the same estimate
// before anything is timed; the program fails otherwise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>

#include <benchmark/benchmark.h>

#include "ceres_identification.hpp"
#include "estimation/least_squares.hpp"
#include "identification_experiments.hpp"
#include "kinsynth/runtime/runtime.hpp"
#include "parse/parser.hpp"
#include "puma560_reduced_position.hpp"
#include "ratio_reporter.hpp"

namespace kinsynth::bench {
namespace {

using K = generated::puma560_reduced_position::Kinematics;
constexpr int kMeasurements = 100;
// Position noise of a laser tracker, so that the fit has a real residual.
constexpr double kNoise = 50e-6;

struct Experiment {
  Model model;
  Observations observations;                 // for the generic identification
  runtime::JointSamples<K> q;                 // the same data for runtime/
  runtime::MeasurementSamples<K> g;
  runtime::ParameterVector<K> nominal, truth;
};

const Experiment& experiment() {
  static const Experiment e = [] {
    Experiment x;
    x.model = load_model(KINSYNTH_PUMA560_REDUCED_MODEL);
    std::mt19937 rng(2024);
    x.nominal = Eigen::Map<const runtime::ParameterVector<K>>(K::model_parameters.data());
    std::uniform_real_distribution<double> error(-1e-3, 1e-3);
    x.truth = x.nominal;
    for (int i = 0; i < K::parameter_count; ++i) x.truth[i] += error(rng);
    x.q.resize(K::dof, kMeasurements);
    for (int i = 0; i < kMeasurements; ++i)
      for (int j = 0; j < K::dof; ++j)
        x.q(j, i) = std::uniform_real_distribution<double>(K::joint_lower[static_cast<std::size_t>(j)],
                                                           K::joint_upper[static_cast<std::size_t>(j)])(rng);
    x.g.resize(K::measurement_size, kMeasurements);
    std::normal_distribution<double> noise(0.0, kNoise);
    for (int i = 0; i < kMeasurements; ++i) {
      K::measure(x.q.col(i).data(), x.truth.data(), x.g.col(i).data(), static_cast<double*>(nullptr));
      for (int r = 0; r < K::measurement_size; ++r) x.g(r, i) += noise(rng);
    }
    x.observations.configurations = x.q;
    x.observations.measured = x.g;
    return x;
  }();
  return e;
}

runtime::ParameterVector<K> runtime_estimate(runtime::IdentificationWorkspace<K>& ws,
                                             runtime::IdentificationSummary* summary = nullptr) {
  const Experiment& e = experiment();
  runtime::ParameterVector<K> p = e.nominal;
  const auto s = runtime::identify_parameters<K>(e.q, e.g, p, ws);
  if (summary) *summary = s;
  return p;
}

void BM_GenericIdentification(benchmark::State& state) {
  const Experiment& e = experiment();
  for (auto _ : state) benchmark::DoNotOptimize(estimate_parameters(e.model, Measurement::Position, e.observations));
}

void BM_RuntimeIdentification(benchmark::State& state) {
  auto ws = std::make_unique<runtime::IdentificationWorkspace<K>>();
  for (auto _ : state) benchmark::DoNotOptimize(runtime_estimate(*ws));
}

BENCHMARK(BM_GenericIdentification)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RuntimeIdentification)->Unit(benchmark::kMillisecond);

// The 1000-measurement experiments (identification_experiments.hpp).
template <class K>
runtime::ParameterVector<K> runtime_solve(const IdentificationExperiment<K>& e, runtime::IdentificationWorkspace<K>& ws,
                                          runtime::IdentificationSummary* summary = nullptr) {
  runtime::ParameterVector<K> p = e.start;
  const auto s = runtime::identify_parameters<K>(e.q, e.g, p, ws);
  if (summary) *summary = s;
  return p;
}

void BM_Runtime_Puma560(benchmark::State& state) {
  auto ws = std::make_unique<runtime::IdentificationWorkspace<PumaKinematics>>();
  for (auto _ : state) benchmark::DoNotOptimize(runtime_solve(puma_experiment(), *ws));
}
BENCHMARK(BM_Runtime_Puma560)->Unit(benchmark::kMillisecond);

void BM_Runtime_Ur5Relative(benchmark::State& state) {
  auto ws = std::make_unique<runtime::IdentificationWorkspace<Ur5RelativeKinematics>>();
  for (auto _ : state) benchmark::DoNotOptimize(runtime_solve(ur5_relative_experiment(), *ws));
}
BENCHMARK(BM_Runtime_Ur5Relative)->Unit(benchmark::kMillisecond);

// Ceres and the runtime minimise the same cost from the same start; their
// estimates are the same when they differ by far less than the estimate's
// own uncertainty: by at most 1 % of each parameter's standard deviation
// (the runtime's covariance at its estimate; sigma is 1e-6 to 1e-5 m or rad
// with 1000 positions at 50 um).
constexpr double ceres_agreement_in_sigma = 0.01;

template <class K>
bool agrees_with_runtime(const char* what, const IdentificationExperiment<K>& e,
                         const std::optional<CeresOutcome>& ceres) {
  if (!ceres) {
    std::printf("%s: Ceres not available, not measured\n", what);
    return true;
  }
  auto ws = std::make_unique<runtime::IdentificationWorkspace<K>>();
  runtime::IdentificationSummary summary;
  const runtime::ParameterVector<K> fast = runtime_solve(e, *ws, &summary);
  const runtime::ParameterVector<K> sigma = ws->solver.covariance.diagonal().cwiseSqrt();
  const runtime::ParameterVector<K> difference = (fast - ceres->estimate).cwiseAbs();
  const double in_sigma = (difference.array() / sigma.array()).maxCoeff();
  const double error = (fast - e.truth).cwiseAbs().maxCoeff();
  const double start_error = (e.start - e.truth).cwiseAbs().maxCoeff();
  std::printf("%s:\n  runtime: %s\n  Ceres: %d iterations, %s\n  estimates differ by at most %.3g (%.3g sigma; "
              "tolerance %.2g sigma, sigma %.3g to %.3g); largest error %.3g at the start, %.3g at the estimate\n",
              what, summary.message().c_str(), ceres->iterations, ceres->report.c_str(), difference.maxCoeff(),
              in_sigma, ceres_agreement_in_sigma, sigma.minCoeff(), sigma.maxCoeff(), start_error, error);
  const bool ok = summary.converged() && ceres->converged && in_sigma <= ceres_agreement_in_sigma;
  if (!ok) std::printf("  FAILED: the two solvers do not reach the same converged estimate\n");
  return ok;
}

bool ceres_estimates_agree() {
  bool ok = agrees_with_runtime("PUMA-560, 25 parameters, 1000 positions, Ceres autodiff", puma_experiment(),
                                ceres_puma_autodiff());
  ok = agrees_with_runtime("PUMA-560, 25 parameters, 1000 positions, Ceres with the generated Jacobian",
                           puma_experiment(), ceres_puma_generated_jacobian()) &&
       ok;
  ok = agrees_with_runtime("UR5, tracker at an unknown place, 21 + 6 parameters, 1000 positions, Ceres autodiff",
                           ur5_relative_experiment(), ceres_ur5_relative_autodiff()) &&
       ok;
  return ok;
}

// Both methods minimise the same cost from the same start: their estimates
// must agree far below the noise-induced error (~1e-5), here to 1e-8.
bool estimates_agree() {
  const Experiment& e = experiment();
  if (e.model.free_parameters().size() != static_cast<std::size_t>(K::parameter_count)) {
    std::printf("the model file and the generated code disagree on the parameter count\n");
    return false;
  }
  const EstimationSummary generic = estimate_parameters(e.model, Measurement::Position, e.observations);
  auto ws = std::make_unique<runtime::IdentificationWorkspace<K>>();
  runtime::IdentificationSummary summary;
  const runtime::ParameterVector<K> fast = runtime_estimate(*ws, &summary);
  double difference = 0, error = 0;
  for (int i = 0; i < K::parameter_count; ++i) {
    const double g = generic.parameters[static_cast<Eigen::Index>(generic.estimated[static_cast<std::size_t>(i)])];
    difference = std::max(difference, std::abs(g - fast[i]));
    error = std::max(error, std::abs(fast[i] - e.truth[i]));
  }
  std::printf("runtime: %s\ngeneric: %s\nlargest difference between the estimates %.3g, largest error %.3g\n",
              summary.message().c_str(), generic.message.c_str(), difference, error);
  return summary.converged() && generic.converged && difference < 1e-8;
}

}  // namespace
}  // namespace kinsynth::bench

int main(int argc, char** argv) {
  using namespace kinsynth::bench;
  kinsynth::bench::initialize_interleaved(argc, argv);
  if (!estimates_agree() || !ceres_estimates_agree()) return 1;
  RatioReporter reporter({
      // 3.6x to 4.1x measured on a loaded 2-core machine; 2x leaves room for
      // the noise of a short smoke run.
      {"PUMA-560, 100 positions: generic identification / runtime", "BM_GenericIdentification",
       "BM_RuntimeIdentification", 2.0},
      {"PUMA-560, 1000 positions: Ceres autodiff / runtime", "BM_Ceres_AutoDiff_Puma560", "BM_Runtime_Puma560", 15},
      {"PUMA-560, 1000 positions: Ceres with generated Jacobian / runtime", "BM_Ceres_GeneratedJacobian_Puma560",
       "BM_Runtime_Puma560", 2},
      {"UR5, tracker placement unknown, 1000 positions: Ceres autodiff / runtime", "BM_Ceres_AutoDiff_Ur5Relative",
       "BM_Runtime_Ur5Relative", 10},
  });
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  // The verdict on the targets is printed above; it does not set the exit
  // status, since timings on a shared machine are measurements, not tests.
  return 0;
}
