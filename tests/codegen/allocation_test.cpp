// Proof of no allocation: operator new and malloc are replaced by counting
// versions (under AddressSanitizer, its allocator's hooks count instead),
// and evaluating every generated function must not call them.
#include <doctest/doctest.h>

#include <cstdlib>
#include <new>

#include "arm7_position.hpp"
#include "puma560_pose.hpp"

namespace {
int allocations = 0;
}

#if defined(__SANITIZE_ADDRESS__)
#define KINSYNTH_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KINSYNTH_ADDRESS_SANITIZER 1
#endif
#endif

#if defined(KINSYNTH_ADDRESS_SANITIZER)
// AddressSanitizer owns malloc and operator new; replacing them would stop
// it at start-up. Its allocator reports every allocation to a hook instead.
#include <sanitizer/allocator_interface.h>
namespace {
void count_allocation(const volatile void*, std::size_t) { ++allocations; }
const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, nullptr);
}  // namespace
#else
#if defined(__GLIBC__)
// glibc's own entry point, so that malloc itself can be counted too.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
namespace {
void* raw_allocate(std::size_t size) { return __libc_malloc(size); }
}  // namespace
#else
namespace {
void* raw_allocate(std::size_t size) { return std::malloc(size); }
}  // namespace
#endif

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = raw_allocate(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace {

template <class Kinematics>
int allocations_during_evaluation() {
  double q[Kinematics::dof];
  for (int j = 0; j < Kinematics::dof; ++j) q[j] = 0.1 * (j + 1);
  double params[Kinematics::parameter_count];
  for (int i = 0; i < Kinematics::parameter_count; ++i) params[i] = Kinematics::model_parameters[static_cast<std::size_t>(i)] + 0.01;
  double rotation[9], position[3], J_q[6 * Kinematics::dof];
  double g[Kinematics::measurement_size], J[Kinematics::measurement_size * Kinematics::parameter_count];
  const int before = allocations;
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
  return allocations - before;
}

TEST_CASE("the counters see an allocation") {
#if defined(KINSYNTH_ADDRESS_SANITIZER)
  REQUIRE(hooks_installed != 0);
#endif
  const int before = allocations;
  int* volatile p = new int(3);
  delete p;
  void* volatile m = std::malloc(16);
  std::free(m);
  CHECK(allocations - before == 2);
}

TEST_CASE("generated functions do not allocate") {
  CHECK(allocations_during_evaluation<kinsynth::generated::puma560_pose::Kinematics>() == 0);
  CHECK(allocations_during_evaluation<kinsynth::generated::arm7_position::Kinematics>() == 0);
}

}  // namespace
