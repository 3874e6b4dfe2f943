#include "analysis/seeded_random.hpp"

#include <cmath>
#include <limits>

namespace kinsynth {

double draw_unit_uniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

double draw_uniform(std::mt19937_64& engine, double lower, double upper) {
  return lower + draw_unit_uniform(engine) * (upper - lower);
}

double draw_normal(std::mt19937_64& engine) {
  for (;;) {
    const double u = 2.0 * draw_unit_uniform(engine) - 1.0;
    const double v = 2.0 * draw_unit_uniform(engine) - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

Eigen::Vector3d draw_normal_vector(std::mt19937_64& engine) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = draw_normal(engine);
  return v;
}

std::uint64_t draw_index(std::mt19937_64& engine, std::uint64_t n) {
  constexpr std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  // 2^64 mod n outputs at the top are redrawn; the 2^64 - (2^64 mod n)
  // outputs in [0, last] fall into each residue class equally often.
  const std::uint64_t last = max - (max % n + 1) % n;
  for (;;) {
    const std::uint64_t x = engine();
    if (x <= last) return x % n;
  }
}

}  // namespace kinsynth
