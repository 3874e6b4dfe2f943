// The operation counts a generated header states (the *_cost constants, from
// which bench prints each function's floor) are the operations its
// single-pose functions perform: a scalar type that counts every
// multiplication, addition, subtraction, negation and sine or cosine runs
// the functions. Frame by frame (support_frame.hpp), its tallies must equal
// the stated counts. Element by element, the evaluation writes out the
// arithmetic of every output and the compiler drops what a function does
// not use; the counting type, whose operations have side effects, performs
// it all, so there the tallies bound the stated counts from above and the
// sines and cosines (one loop over all joints) are equal.
#include <doctest/doctest.h>

#include <cmath>

#include "arm7_position.hpp"
#include "puma560_pose.hpp"
#include "scara_position.hpp"

namespace counting {

struct Tally {
  int multiplications = 0;
  int additions = 0;
  int sin_cos = 0;
  int uncounted = 0;  // what no stated count includes (a pose measurement's rotation vector)
};
inline Tally tally;

struct Counted {
  double value = 0;
  Counted() = default;
  explicit Counted(double v) : value(v) {}
};
inline Counted operator+(Counted a, Counted b) { return ++tally.additions, Counted(a.value + b.value); }
inline Counted operator-(Counted a, Counted b) { return ++tally.additions, Counted(a.value - b.value); }
inline Counted operator-(Counted a) { return ++tally.additions, Counted(-a.value); }
inline Counted operator*(Counted a, Counted b) { return ++tally.multiplications, Counted(a.value * b.value); }
inline Counted sin(Counted a) { return ++tally.sin_cos, Counted(std::sin(a.value)); }
inline Counted cos(Counted a) { return ++tally.sin_cos, Counted(std::cos(a.value)); }
inline Counted operator/(Counted a, Counted b) { return ++tally.uncounted, Counted(a.value / b.value); }
inline Counted sqrt(Counted a) { return ++tally.uncounted, Counted(std::sqrt(a.value)); }
inline Counted atan2(Counted y, Counted x) { return ++tally.uncounted, Counted(std::atan2(y.value, x.value)); }
inline bool operator<(Counted a, Counted b) { return ++tally.uncounted, a.value < b.value; }
inline bool operator>(Counted a, Counted b) { return ++tally.uncounted, a.value > b.value; }

}  // namespace counting

namespace {

using counting::Counted;
using counting::tally;

// The form of the header's single-pose evaluation (the comment above its
// detail::evaluate says which).
enum class Form { frame_by_frame, element_by_element };

void check_tally(Form form, const kinsynth::support::OperationCount& stated) {
  if (form == Form::frame_by_frame) {
    CHECK(tally.multiplications == stated.multiplications);
    CHECK(tally.additions == stated.additions);
  } else {
    CHECK(tally.multiplications >= stated.multiplications);
    CHECK(tally.additions >= stated.additions);
  }
  CHECK(tally.sin_cos == stated.sin_cos);
  CHECK(tally.uncounted == 0);
  tally = {};
}

template <class K>
void check_costs(Form form, const kinsynth::support::OperationCount& forward_kinematics,
                 const kinsynth::support::OperationCount& flange_pose,
                 const kinsynth::support::OperationCount& pose_and_joint_jacobian,
                 const kinsynth::support::OperationCount& measure) {
  Counted q[K::dof], params[K::parameter_count];
  for (int j = 0; j < K::dof; ++j) q[j] = Counted(0.3 * (j + 1) - 0.7);
  for (int i = 0; i < K::parameter_count; ++i)
    params[i] = Counted(K::model_parameters[static_cast<std::size_t>(i)] + 0.01);
  const typename K::template Prepared<Counted> prep = K::prepare(params);
  Counted rotation[9], position[3], J[6 * K::dof];
  tally = {};
  K::forward_kinematics(q, prep, rotation, position);
  check_tally(form, forward_kinematics);
  K::flange_pose(q, prep, rotation, position);
  check_tally(form, flange_pose);
  K::pose_and_joint_jacobian(q, prep, rotation, position, J);
  check_tally(form, pose_and_joint_jacobian);
  // measure for position measurements (a pose measurement's rotation
  // vector, with its square root and arctangent, is not in the count).
  if constexpr (K::measurement_size == 3) {
    Counted g[3], J_g[3 * K::parameter_count];
    K::measure(q, prep, g, J_g);
    check_tally(form, measure);
  }
}

TEST_CASE("the stated operation counts of the single-pose functions are the operations performed") {
  SUBCASE("PUMA-560, pose measurement (the DH chain as written), frame by frame") {
    namespace k = kinsynth::generated::puma560_pose;
    check_costs<k::Kinematics>(Form::frame_by_frame, k::forward_kinematics_cost, k::flange_pose_cost,
                               k::pose_and_joint_jacobian_cost, k::measure_cost);
  }
  SUBCASE("7-joint arm, frame by frame") {
    namespace k = kinsynth::generated::arm7_position;
    check_costs<k::Kinematics>(Form::frame_by_frame, k::forward_kinematics_cost, k::flange_pose_cost,
                               k::pose_and_joint_jacobian_cost, k::measure_cost);
  }
  SUBCASE("SCARA, with a prismatic joint, element by element") {
    namespace k = kinsynth::generated::scara_position;
    check_costs<k::Kinematics>(Form::element_by_element, k::forward_kinematics_cost, k::flange_pose_cost,
                               k::pose_and_joint_jacobian_cost, k::measure_cost);
  }
}

}  // namespace
