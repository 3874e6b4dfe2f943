// Instantiates every generated function of a few headers in float and
// double, for the warning checks: Clang's (-fsyntax-only), and GCC's and
// Clang's for x86-64-v3, whose AVX columns are other code.
// Among them prismatic joints (Stanford, mixed_chain), whose batch code
// reads q directly.
#include "arm7_pose.hpp"
#include "mixed_chain_pose.hpp"
#include "puma560_position.hpp"
#include "stanford_pose.hpp"

#include "instantiate_entry_points.hpp"

int main() {
  instantiate_entry_points<kinsynth::generated::arm7_pose::Kinematics, float>();
  instantiate_entry_points<kinsynth::generated::arm7_pose::Kinematics, double>();
  instantiate_entry_points<kinsynth::generated::puma560_position::Kinematics, float>();
  instantiate_entry_points<kinsynth::generated::puma560_position::Kinematics, double>();
  instantiate_entry_points<kinsynth::generated::stanford_pose::Kinematics, double>();
  instantiate_entry_points<kinsynth::generated::mixed_chain_pose::Kinematics, float>();
}
