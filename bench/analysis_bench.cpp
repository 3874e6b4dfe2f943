// bench_analysis: the identifiability analysis of the PUMA-560 complete model
// (48 parameters) over m = 500 configurations, against the budget of 100 ms,
// and the rank decision's SVD against Eigen's one-sided Jacobi SVD as the
// textbook baseline (decide_rank reduces J_a by a QR first).
#include <cstdio>
#include <string>

#include <Eigen/SVD>
#include <benchmark/benchmark.h>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/complete_model.hpp"
#include "analysis/identifiability.hpp"
#include "analysis/rank.hpp"
#include "parse/parser.hpp"
#include "best_time.hpp"
#include "ratio_reporter.hpp"

namespace kinsynth::bench {
namespace {

constexpr int kSamples = 500;
constexpr double kBudgetMilliseconds = 100.0;

const Model& puma_nominal() {
  static const Model m = load_model(KINSYNTH_PUMA560_MODEL);
  return m;
}

const Model& puma_complete() {
  static const Model m = complete_model(puma_nominal());
  return m;
}

const Eigen::MatrixXd& puma_pose_jacobian() {
  static const Eigen::MatrixXd J =
      aggregated_jacobian(puma_complete(), {MeasurementKind::Pose, std::nullopt}, {kSamples, 1}).J;
  return J;
}

void analysis(benchmark::State& state, MeasurementKind kind) {
  AnalysisOptions options;
  options.sampling = {kSamples, 1};
  for (auto _ : state) benchmark::DoNotOptimize(analyze_identifiability(puma_nominal(), {kind, std::nullopt}, options));
}
void BM_Analysis_Pose(benchmark::State& s) { analysis(s, MeasurementKind::Pose); }
void BM_Analysis_Position(benchmark::State& s) { analysis(s, MeasurementKind::Position); }
void BM_Analysis_RelativePosition(benchmark::State& s) { analysis(s, MeasurementKind::RelativePosition); }

void BM_AggregatedJacobian(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(aggregated_jacobian(puma_complete(), {MeasurementKind::Pose, std::nullopt}, {kSamples, 1}));
}

void BM_DecideRank(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(decide_rank(puma_pose_jacobian()));
}

// The same column scaling, then Jacobi SVD with its QR preconditioner.
void BM_JacobiSvd(benchmark::State& state) {
  const Eigen::MatrixXd& J = puma_pose_jacobian();
  for (auto _ : state) {
    const Eigen::MatrixXd scaled = J * J.colwise().norm().cwiseInverse().asDiagonal();
    benchmark::DoNotOptimize(Eigen::JacobiSVD<Eigen::MatrixXd>(scaled, Eigen::ComputeFullV).singularValues());
  }
}

BENCHMARK(BM_Analysis_Pose)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Analysis_Position)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Analysis_RelativePosition)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AggregatedJacobian)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecideRank)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JacobiSvd)->Unit(benchmark::kMillisecond);

// The best of several runs of the whole pose analysis, in milliseconds.
double best_analysis_milliseconds() {
  AnalysisOptions options;
  options.sampling = {kSamples, 1};
  return best_milliseconds(10, [&] {
    return analyze_identifiability(puma_nominal(), {MeasurementKind::Pose, std::nullopt}, options);
  });
}

}  // namespace
}  // namespace kinsynth::bench

int main(int argc, char** argv) {
  using namespace kinsynth::bench;
  kinsynth::bench::initialize_interleaved(argc, argv);
  RatioReporter reporter({{"rank decision: QR then SVD of R vs Jacobi SVD of J_a", "BM_JacobiSvd", "BM_DecideRank", 1.0}});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double ms = best_analysis_milliseconds();
  std::printf("analysis of the PUMA-560 complete model (48 parameters, m = %d, pose): %.2f ms, %.1f x under the "
              "%.0f ms budget\n",
              kSamples, ms, kBudgetMilliseconds / ms, kBudgetMilliseconds);
  benchmark::Shutdown();
  // The verdict on the targets is printed above; it does not set the exit
  // status, since timings on a shared machine are measurements, not tests.
  return 0;
}
