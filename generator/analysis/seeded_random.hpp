// Random draws that depend only on the seed. The C++ standard fixes every
// output of std::mt19937_64, but not the algorithms of the std::
// distributions (libstdc++, libc++ and MSVC turn the same engine output into
// different normal and uniform values, and std::shuffle into different
// orders). Every draw the tool makes from a seed (sampled configurations,
// simulated errors and noise, random plans) goes through these functions,
// so `--seed` gives the same numbers with any standard library. The normal
// draw calls std::log and std::sqrt; sqrt is exact and the log of glibc,
// musl and the Microsoft library are correctly rounded on these arguments
// in practice, so that remains the one platform dependence.
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace kinsynth {

// Uniform in [0, 1): the top 53 bits of one engine output times 2^-53, so
// every value is a multiple of 2^-53 and exactly representable.
double draw_unit_uniform(std::mt19937_64& engine);

// Uniform in [lower, upper): lower + u (upper - lower).
double draw_uniform(std::mt19937_64& engine, double lower, double upper);

// Standard normal by Marsaglia's polar method: u, v = 2 draw_unit_uniform() - 1
// until 0 < s = u^2 + v^2 < 1, then u sqrt(-2 ln(s) / s). The second normal
// of the pair, v sqrt(-2 ln(s) / s), is dropped, so that a draw depends only
// on the engine's state and not on an earlier call.
double draw_normal(std::mt19937_64& engine);

// Three standard normals drawn in the order x, y, z (the order in which
// the arguments of Vector3d(draw_normal(e), ...) are evaluated is not
// specified, and compilers differ).
Eigen::Vector3d draw_normal_vector(std::mt19937_64& engine);

// Uniform in {0, ..., n - 1} for n >= 1, without the bias of engine() % n:
// outputs at or above the largest multiple of n are drawn again.
std::uint64_t draw_index(std::mt19937_64& engine, std::uint64_t n);

// Fisher-Yates with draw_index: every order equally likely.
template <class T>
void shuffle_seeded(std::vector<T>& values, std::mt19937_64& engine) {
  for (std::size_t i = values.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(draw_index(engine, i));
    std::swap(values[i - 1], values[j]);
  }
}

}  // namespace kinsynth
