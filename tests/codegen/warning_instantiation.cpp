// Instantiates every generated function of a few headers in float and
// double, for the warning checks: Clang's (-fsyntax-only), and GCC's and
// Clang's for x86-64-v3, whose AVX columns are other code.
// Among them prismatic joints (Stanford, mixed_chain), whose batch code
// reads q directly.
#include "arm7_pose.hpp"
#include "mixed_chain_pose.hpp"
#include "puma560_position.hpp"
#include "stanford_pose.hpp"

template <class K, class T>
void instantiate() {
  T q[K::dof] = {}, params[K::parameter_count] = {}, rotation[9], position[3], J_q[6 * K::dof];
  T g[K::measurement_size], J[K::measurement_size * K::parameter_count];
  K::forward_kinematics(q, params, rotation, position);
  K::joint_jacobian(q, params, J_q);
  K::measure(q, params, g, J);
  K::pose_and_joint_jacobian(q, params, rotation, position, J_q);
  K::forward_kinematics_batch(1, q, params, rotation, position);
  K::joint_jacobian_batch(1, q, params, J_q);
  K::measure_batch(1, q, params, g, J);
  K::pose_and_joint_jacobian_batch(1, q, params, rotation, position, J_q);
}

int main() {
  instantiate<kinsynth::generated::arm7_pose::Kinematics, float>();
  instantiate<kinsynth::generated::arm7_pose::Kinematics, double>();
  instantiate<kinsynth::generated::puma560_position::Kinematics, float>();
  instantiate<kinsynth::generated::puma560_position::Kinematics, double>();
  instantiate<kinsynth::generated::stanford_pose::Kinematics, double>();
  instantiate<kinsynth::generated::mixed_chain_pose::Kinematics, float>();
}
