// The joints' sines and cosines as the generated code takes them, and the
// batch code's multiplications and additions: the polynomial over one
// pose's joint angles (support::sincos_all, the single-pose code's loop),
// the polynomial over arrays of poses and multiply-add chains across poses
// (the batch code's), all compiled as that code is, so that the compiler
// vectorises them as it vectorises the generated code.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "kinsynth/generated_support.hpp"
#include "puma560_inputs.hpp"

namespace kinsynth::bench {
namespace {

// One pose's six joint angles per iteration, taken in turn from the
// configuration pool, so the arguments are those the generated code sees.
void BM_Floor_SinCos(benchmark::State& state) {
  const std::vector<double> angles = packed_configurations();
  constexpr std::size_t joints = 6;
  std::size_t offset = 0;
  for (auto _ : state) {
    double x[joints], s[joints], c[joints];
    for (std::size_t j = 0; j < joints; ++j) x[j] = angles[offset + j];
    support::sincos_all(x, s, c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
    benchmark::ClobberMemory();
    offset = (offset + joints) % angles.size();
  }
  state.counters["operations"] = joints;
}
BENCHMARK(BM_Floor_SinCos);

// The batch code's call: support::sincos_lanes over one lane vector per
// joint, here one joint's angles of the 256 configurations as 256 / lanes
// vectors of V.
template <class V>
void time_batch_sincos(benchmark::State& state) {
  constexpr int lanes = sizeof(V) / sizeof(double), angles = 256, vectors = angles / lanes;
  const std::vector<Eigen::VectorXd>& configurations = puma560_dh_inputs().configurations;
  double values[angles];
  for (int i = 0; i < angles; ++i) values[i] = configurations[static_cast<std::size_t>(i) % configurations.size()][1];
  V x[vectors], s[vectors], c[vectors];
  for (int v = 0; v < vectors; ++v) support::gather(x[v], values + v * lanes, 1, lanes);
  for (auto _ : state) {
    support::sincos_lanes(x, s, c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
    benchmark::ClobberMemory();
  }
  state.counters["operations"] = angles;
}

// Independent multiply-add chains across a block of poses, as the batch
// code's inner loops are: eight vectors of Lanes doubles, enough in flight
// to cover the latency of both operations.
template <int Lanes>
KINSYNTH_SUPPORT_INLINE void time_batch_flop(benchmark::State& state) {
  constexpr int lanes = 8 * Lanes, rounds = 64;
  double a = 0.9999999, b = 1e-9;
  benchmark::DoNotOptimize(a);
  benchmark::DoNotOptimize(b);
  std::array<double, lanes> x{};
  for (int k = 0; k < lanes; ++k) x[static_cast<std::size_t>(k)] = 1.0 + 1e-3 * k;
  for (auto _ : state) {
    for (int r = 0; r < rounds; ++r)
      for (double& v : x) v = v * a + b;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["operations"] = 2.0 * lanes * rounds;
}

#if defined(KINSYNTH_SUPPORT_WIDE_DISPATCH)
// The flops as the batch code's wide path runs them: compiled for AVX2.
KINSYNTH_SUPPORT_WIDE_TARGET void time_wide_batch_flop(benchmark::State& state) { time_batch_flop<4>(state); }
#endif

// Both on the path the batch functions take on this processor: four lanes
// compiled for AVX2 where a build for SSE2 runs on a processor with it
// (support::wide_lanes_available), else the native vectors.
void BM_Floor_BatchSinCos(benchmark::State& state) {
#if defined(KINSYNTH_SUPPORT_WIDE_DISPATCH)
  if (support::wide_lanes_available()) return time_batch_sincos<support::wide_double>(state);
#endif
  time_batch_sincos<support::Lanes<double>::type>(state);
}
BENCHMARK(BM_Floor_BatchSinCos);

void BM_Floor_BatchFlop(benchmark::State& state) {
#if defined(KINSYNTH_SUPPORT_WIDE_DISPATCH)
  if (support::wide_lanes_available()) return time_wide_batch_flop(state);
#endif
  time_batch_flop<support::Lanes<double>::count>(state);
}
BENCHMARK(BM_Floor_BatchFlop);

}  // namespace
}  // namespace kinsynth::bench
