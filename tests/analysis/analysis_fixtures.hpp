// Models shared by the analysis tests: the reference robots from their
// files and random arms with random nominal geometry.
#pragma once

#include <random>
#include <string>

#include "model/model.hpp"

namespace kinsynth::testing {

Model reference_robot(const std::string& name);

// A complete model [Tx Ty Tz Rx Ry Rz]_0 J1 [..]_1 ... Jn [..]_n with random
// nominal blocks (translations within 0.3 m, angles within 1 rad, so no block
// is near the Ry = +-90 deg degeneracy), joints about/along z, revolute with
// probability 2/3, and a random tool point within 0.1 m.
struct RandomArm {
  Model model;
  int revolute = 0;
  int prismatic = 0;
};
RandomArm random_complete_arm(std::mt19937& rng, int joints);

}  // namespace kinsynth::testing
