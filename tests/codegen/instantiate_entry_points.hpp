// Calls every entry point of a generated header's Kinematics K with scalar
// T (both batch layouts included), so that a compiler instantiates all of
// them: for the warning checks (warning_instantiation.cpp) and the C++17
// consumers (cxx17_consumer.sh). Include it after the generated header.
#pragma once

template <class K, class T>
void instantiate_entry_points() {
  T q[K::dof] = {}, params[K::parameter_count] = {}, rotation[9], position[3], J_q[6 * K::dof];
  T g[K::measurement_size], J[K::measurement_size * K::parameter_count];
  K::forward_kinematics(q, params, rotation, position);
  K::joint_jacobian(q, params, J_q);
  K::measure(q, params, g, J);
  K::pose_and_joint_jacobian(q, params, rotation, position, J_q);
  K::forward_kinematics_batch(1, q, params, rotation, position);
  K::joint_jacobian_batch(1, q, params, J_q);
  K::measure_batch(1, q, params, g, J);
  K::measure_batch(1, q, params, g, J, kinsynth::support::element_major(1));
  K::pose_and_joint_jacobian_batch(1, q, params, rotation, position, J_q);
}
