// The cost of the two things a kinematic evaluation cannot avoid, measured
// on this machine in the same run: one joint's sine and cosine (a library
// call, as in the single-pose code) and one floating-point operation
// (multiplication or addition) at full throughput. A function's floor is
// its joints' sincos plus its counted flops at these costs. This file is
// compiled without auto-vectorisation (CMakeLists.txt): it measures scalar
// operations, those of one-pose code.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "puma560_inputs.hpp"

namespace kinsynth::bench {
namespace {

// Joint angles of the configuration pool, so the arguments are those the
// generated code sees.
std::vector<double> joint_angles() {
  std::vector<double> angles;
  for (const Eigen::VectorXd& q : puma560_dh_inputs().configurations)
    angles.insert(angles.end(), q.data(), q.data() + q.size());
  return angles;
}

// sin and cos of one argument, as the generated code writes them (the
// compiler may fuse them into one sincos call, as it may there).
void BM_Floor_SinCos(benchmark::State& state) {
  const std::vector<double> angles = joint_angles();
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
BENCHMARK(BM_Floor_SinCos);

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
