// Proof of no allocation: operator new and malloc are replaced by counting
// versions (support/malloc_counter.cpp; under AddressSanitizer, its
// allocator's hooks count instead), and evaluating every generated function
// must not call them.
#include <doctest/doctest.h>

#include <cstdlib>

#include "arm7_position.hpp"
#include "puma560_pose.hpp"
#include "support/malloc_counter.hpp"

namespace {

template <class Kinematics>
int allocations_during_evaluation() {
  double q[Kinematics::dof];
  for (int j = 0; j < Kinematics::dof; ++j) q[j] = 0.1 * (j + 1);
  double params[Kinematics::parameter_count];
  for (int i = 0; i < Kinematics::parameter_count; ++i) params[i] = Kinematics::model_parameters[static_cast<std::size_t>(i)] + 0.01;
  double rotation[9], position[3], J_q[6 * Kinematics::dof];
  double g[Kinematics::measurement_size], J[Kinematics::measurement_size * Kinematics::parameter_count];
  const long before = kinsynth::testing::heap_allocations();
  for (int n = 0; n < 100; ++n) {
    Kinematics::forward_kinematics(q, params, rotation, position);
    Kinematics::joint_jacobian(q, params, J_q);
    Kinematics::measure(q, params, g, J);
    Kinematics::measure(q, params, g, static_cast<double*>(nullptr));
    Kinematics::forward_kinematics_batch(1, q, params, rotation, position);
    Kinematics::joint_jacobian_batch(1, q, params, J_q);
    Kinematics::measure_batch(1, q, params, g, J);
    Kinematics::pose_and_joint_jacobian(q, params, rotation, position, J_q);
    Kinematics::pose_and_joint_jacobian_batch(1, q, params, rotation, position, J_q);
    q[0] += position[0] * 1e-3 + J[0] * 1e-3;  // keeps the calls from being optimised away
  }
  return static_cast<int>(kinsynth::testing::heap_allocations() - before);
}

TEST_CASE("the counters see an allocation") {
  REQUIRE(kinsynth::testing::heap_allocations_counted());
  const long before = kinsynth::testing::heap_allocations();
  int* volatile p = new int(3);
  delete p;
  void* volatile m = std::malloc(16);
  std::free(m);
  CHECK(kinsynth::testing::heap_allocations() - before == 2);
}

TEST_CASE("generated functions do not allocate") {
  CHECK(allocations_during_evaluation<kinsynth::generated::puma560_pose::Kinematics>() == 0);
  CHECK(allocations_during_evaluation<kinsynth::generated::arm7_position::Kinematics>() == 0);
}

}  // namespace
