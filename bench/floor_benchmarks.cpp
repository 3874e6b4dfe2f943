// The scalar costs of one-pose code, measured on this machine in the same
// run: one floating-point operation (multiplication or addition) at full
// throughput, the flop unit of a single-pose function's floor, and, for
// comparison, a joint's sine and cosine by library calls (what the
// single-pose code's polynomial loop, timed in floor_batch_benchmarks.cpp,
// replaces). This file is compiled without auto-vectorisation
// (CMakeLists.txt): it measures scalar operations.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "puma560_inputs.hpp"

namespace kinsynth::bench {
namespace {

// sin and cos of one argument by the library (the compiler may fuse them
// into one sincos call).
void BM_Floor_LibrarySinCos(benchmark::State& state) {
  const std::vector<double> angles = packed_configurations();  // the arguments the generated code sees
  constexpr std::size_t per_iteration = 6;
  std::size_t offset = 0;
  for (auto _ : state) {
    std::array<double, 2 * per_iteration> out{};
    for (std::size_t j = 0; j < per_iteration; ++j) {
      const double x = angles[offset + j];
      out[2 * j] = std::cos(x);
      out[2 * j + 1] = std::sin(x);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    offset = (offset + per_iteration) % angles.size();
  }
  state.counters["operations"] = per_iteration;
}
BENCHMARK(BM_Floor_LibrarySinCos);

// Twelve independent multiply-add chains: enough in flight to cover the
// latency of both operations, so the time is the throughput of scalar
// multiplications and additions.
void BM_Floor_Flop(benchmark::State& state) {
  constexpr int chains = 12, rounds = 64;
  double a = 0.9999999, b = 1e-9;
  benchmark::DoNotOptimize(a);
  benchmark::DoNotOptimize(b);
  std::array<double, chains> x{};
  for (int k = 0; k < chains; ++k) x[static_cast<std::size_t>(k)] = 1.0 + 1e-3 * k;
  for (auto _ : state) {
    for (int r = 0; r < rounds; ++r)
      for (double& v : x) v = v * a + b;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["operations"] = 2.0 * chains * rounds;
}
BENCHMARK(BM_Floor_Flop);

}  // namespace
}  // namespace kinsynth::bench
