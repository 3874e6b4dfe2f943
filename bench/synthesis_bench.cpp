// bench_synthesis: the synthesis of reduced models (rules and columns) for the
// PUMA-560 and the 7-axis arm, each with its rank proof, against a budget of
// 500 ms for the largest case; the aggregated Jacobian of the complete model
// is the baseline: every synthesis builds three such Jacobians (the
// selection or the rules' guard, then the two of the proof).
#include <cstdio>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/complete_model.hpp"
#include "parse/parser.hpp"
#include "best_time.hpp"
#include "ratio_reporter.hpp"
#include "synthesis/synthesize.hpp"

namespace kinsynth::bench {
namespace {

constexpr double kBudgetMilliseconds = 500.0;

const Model& robot(const char* path) {
  static std::map<std::string, Model> loaded;
  auto it = loaded.find(path);
  if (it == loaded.end()) it = loaded.emplace(path, load_model(path)).first;
  return it->second;
}

void synthesis(benchmark::State& state, const char* path, MeasurementKind kind, SynthesisMethod method) {
  SynthesisOptions options;
  options.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(synthesize(robot(path), {kind, std::nullopt}, options));
}

void BM_Puma_Position_Rules(benchmark::State& s) {
  synthesis(s, KINSYNTH_PUMA560_MODEL, MeasurementKind::Position, SynthesisMethod::Rules);
}
void BM_Puma_Position_Columns(benchmark::State& s) {
  synthesis(s, KINSYNTH_PUMA560_MODEL, MeasurementKind::Position, SynthesisMethod::Columns);
}
void BM_Arm7_RelativePose_Rules(benchmark::State& s) {
  synthesis(s, KINSYNTH_ARM7_MODEL, MeasurementKind::RelativePose, SynthesisMethod::Rules);
}
void BM_Arm7_RelativePose_Columns(benchmark::State& s) {
  synthesis(s, KINSYNTH_ARM7_MODEL, MeasurementKind::RelativePose, SynthesisMethod::Columns);
}

// One aggregated Jacobian of the PUMA-560 complete model, default sampling.
void BM_Puma_Position_CompleteJacobian(benchmark::State& state) {
  const Model complete = complete_model(robot(KINSYNTH_PUMA560_MODEL));
  for (auto _ : state)
    benchmark::DoNotOptimize(aggregated_jacobian(complete, {MeasurementKind::Position, std::nullopt}, {}));
}

BENCHMARK(BM_Puma_Position_CompleteJacobian)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma_Position_Rules)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma_Position_Columns)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arm7_RelativePose_Rules)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arm7_RelativePose_Columns)->Unit(benchmark::kMillisecond);

// The best of several runs of the largest case, in milliseconds.
double best_arm7_milliseconds() {
  SynthesisOptions options;
  options.method = SynthesisMethod::Columns;
  return best_milliseconds(5, [&] {
    return synthesize(robot(KINSYNTH_ARM7_MODEL), {MeasurementKind::RelativePose, std::nullopt}, options);
  });
}

}  // namespace
}  // namespace kinsynth::bench

int main(int argc, char** argv) {
  using namespace kinsynth::bench;
  kinsynth::bench::initialize_interleaved(argc, argv);
  // A synthesis builds three aggregated Jacobians (selection or guard, and
  // the two of the proof) and decides three ranks by SVD, which dominate:
  // measured at about 11 complete-model Jacobians; the bound is 40.
  RatioReporter reporter({{"PUMA-560 position synthesis by rules vs one complete-model Jacobian",
                           "BM_Puma_Position_CompleteJacobian", "BM_Puma_Position_Rules", 1.0 / 40.0},
                          {"PUMA-560 position synthesis by columns vs one complete-model Jacobian",
                           "BM_Puma_Position_CompleteJacobian", "BM_Puma_Position_Columns", 1.0 / 40.0}});
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double ms = best_arm7_milliseconds();
  std::printf("synthesis of the 7-axis arm (55-parameter complete model, relative pose, columns, with proof): "
              "%.2f ms, %.1f x under the %.0f ms budget\n",
              ms, kBudgetMilliseconds / ms, kBudgetMilliseconds);
  benchmark::Shutdown();
  // The verdict on the targets is printed above; it does not set the exit
  // status, since timings on a shared machine are measurements, not tests.
  return 0;
}
