// print_pose q1 ... q6: the PUMA-560 tool pose at the given joint values
// (radians), from code generated at build time, with the nominal parameters.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "puma560.hpp"

namespace robot = kinsynth::generated::puma560;

int main(int argc, char** argv) {
  if (argc != robot::dof + 1) {
    std::fprintf(stderr, "usage: %s q1 ... q%d (radians)\n", argv[0], robot::dof);
    return 2;
  }
  std::array<double, robot::dof> q{};
  for (int i = 0; i < robot::dof; ++i) {
    char* end = nullptr;
    q[static_cast<std::size_t>(i)] = std::strtod(argv[i + 1], &end);
    if (end == argv[i + 1] || *end != '\0') {
      std::fprintf(stderr, "print_pose: '%s' is not a number\n", argv[i + 1]);
      return 2;
    }
  }
  std::array<double, 9> rotation{};
  std::array<double, 3> position{};
  robot::forward_kinematics(q.data(), robot::model_parameters.data(), rotation.data(), position.data());

  // Round-trip precision, so a caller can compare with its own numbers.
  std::printf("position %.17g %.17g %.17g\n", position[0], position[1], position[2]);
  std::printf("rotation");
  for (const double r : rotation) std::printf(" %.17g", r);
  std::printf("\n");
  return 0;
}
