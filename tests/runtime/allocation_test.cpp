// Identification runs from its workspace: no heap allocation inside
// identify_parameters or parameter_covariance, whatever the number of
// measurements. Eigen reports its own allocations through eigen_assert
// when EIGEN_RUNTIME_NO_MALLOC is defined; the global operator new is
// counted by allocation_counter.cpp.
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(condition) ::kinsynth::testing::note_eigen_check(static_cast<bool>(condition))
namespace kinsynth::testing {
inline int failed_eigen_checks = 0;
inline void note_eigen_check(bool ok) { failed_eigen_checks += ok ? 0 : 1; }
}  // namespace kinsynth::testing

#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <memory>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "kinsynth/runtime/runtime.hpp"
#include "planar2r_closed_form.hpp"
#include "generated/puma560_pose.hpp"
#include "generated/puma560_position.hpp"
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

template <class K>
void check_no_allocation(int measurements) {
  std::mt19937 rng(81);
  const auto q = testing::random_configurations<K>(measurements, 2.5, rng);
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  truth[3] += 0.003;
  truth[2] -= 0.002;
  const auto g = testing::simulate<K>(q, truth, 1e-5, rng);
  auto estimate = testing::nominal<K>();
  auto ws = std::make_unique<runtime::IdentificationWorkspace<K>>();
  runtime::ParameterMatrix<K> cov;
  runtime::IdentificationSummary summary;
  bool have_covariance = false;
  long allocations = 0;
  testing::failed_eigen_checks = 0;
  {
    Eigen::internal::set_is_malloc_allowed(false);
    testing::AllocationCounter counter;
    summary = runtime::identify_parameters<K>(q, g, estimate, *ws);
    have_covariance = runtime::parameter_covariance<K>(q, estimate, 1e-5, *ws, cov);
    allocations = counter.count();
    Eigen::internal::set_is_malloc_allowed(true);
  }
  INFO(summary.message());
  CHECK(summary.converged());
  CHECK(summary.iterations > 1);  // it did iterate
  CHECK(have_covariance);
  CHECK(allocations == 0);
  CHECK(testing::failed_eigen_checks == 0);
}

TEST_CASE("identification and covariance allocate nothing") {
  check_no_allocation<testing::Planar2rPosition>(16);
  check_no_allocation<testing::Planar2rPosition>(1000);
  check_no_allocation<testing::Planar2rPose>(50);
}

TEST_CASE("on generated code, through the prepared batch path, identification allocates nothing") {
  check_no_allocation<generated::puma560_position::Kinematics>(13);
  check_no_allocation<generated::puma560_position::Kinematics>(1000);
  check_no_allocation<generated::puma560_pose::Kinematics>(50);
}

TEST_CASE("the probes work: an Eigen allocation is noticed") {
  testing::failed_eigen_checks = 0;
  long allocations = 0;
  {
    Eigen::internal::set_is_malloc_allowed(false);
    testing::AllocationCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    std::vector<int> w(10);
    allocations = counter.count();
    Eigen::internal::set_is_malloc_allowed(true);
  }
  CHECK(testing::failed_eigen_checks > 0);
  CHECK(allocations > 0);
}

}  // namespace
}  // namespace kinsynth
