// The generated header of one robot and measurement type (chosen by the
// build: KINSYNTH_GENERATED_HEADER, _NAMESPACE, KINSYNTH_MODEL_PATH,
// KINSYNTH_MEASURE_POSE) against the generator's numeric kinematics and
// against central finite differences, at random joint values and random
// non-nominal parameter values, in double and in float.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include KINSYNTH_GENERATED_HEADER
#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "parse/parser.hpp"

namespace gen = kinsynth::generated::KINSYNTH_GENERATED_NAMESPACE;

namespace kinsynth {
namespace {

constexpr Measurement measurement = KINSYNTH_MEASURE_POSE ? Measurement::Pose : Measurement::Position;

// Both sides evaluate the same products of ~30 factors in double in a
// different order: 1e-12 is a thousand times the round-off on values of
// order 1 m or 1 rad.
constexpr double exact_tolerance = 1e-12;
// Central differences with h = 1e-6: truncation error ~h^2 = 1e-12 and
// round-off ~eps/h = 2e-10 on values of order 1.
constexpr double step = 1e-6;
constexpr double difference_tolerance = 1e-8;
// float: ~100 roundings of 6e-8 on values of order 1.
constexpr double float_tolerance = 1e-4;
// Entry points that share the chain compute the same values in the same
// order, so they agree in every bit; with fused multiply-adds (FMA, which
// GCC contracts a*b+c into by default) the compiler may fuse differently in
// each instantiation, each fusion one rounding fewer, so then they agree to
// a few units in the last place of values up to pi.
#if defined(__FMA__)
constexpr double same_chain_tolerance = 16 * std::numeric_limits<double>::epsilon();
#else
constexpr double same_chain_tolerance = 0.0;
#endif

struct Point {
  Eigen::VectorXd q;
  Eigen::VectorXd all_params;   // Model::parameters order; fixed ones at nominal
  Eigen::VectorXd free_params;  // the generated params array
};

const Model& robot() {
  static const Model model = load_model(KINSYNTH_MODEL_PATH);
  return model;
}

std::vector<Point> random_points() {
  const Model& model = robot();
  const std::vector<std::size_t> free = model.free_parameters();
  std::mt19937 rng(5);
  std::vector<Point> points;
  for (int n = 0; n < 20; ++n) {
    Point p;
    p.q.resize(static_cast<Eigen::Index>(model.dof()));
    for (std::size_t j = 0; j < model.dof(); ++j)
      p.q[static_cast<Eigen::Index>(j)] =
          std::uniform_real_distribution<double>(model.joints[j].lower, model.joints[j].upper)(rng);
    // Fixed parameters stay at nominal: the generated code has them as numbers.
    p.all_params = model.nominal_parameters();
    p.free_params.resize(static_cast<Eigen::Index>(free.size()));
    for (std::size_t c = 0; c < free.size(); ++c) {
      // 0.05 m or rad away from nominal: far from the nominal values that
      // folding could have baked in, still a realistic geometric error.
      p.all_params[static_cast<Eigen::Index>(free[c])] += std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
      p.free_params[static_cast<Eigen::Index>(c)] = p.all_params[static_cast<Eigen::Index>(free[c])];
    }
    points.push_back(p);
  }
  return points;
}

Eigen::MatrixXd free_columns(const Eigen::MatrixXd& all) {
  const std::vector<std::size_t> free = robot().free_parameters();
  Eigen::MatrixXd out(all.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t c = 0; c < free.size(); ++c) out.col(static_cast<Eigen::Index>(c)) = all.col(static_cast<Eigen::Index>(free[c]));
  return out;
}

double max_abs(const Eigen::MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

struct Pose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d position;
};

Pose generated_pose(const double* q, const double* params) {
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R;
  Eigen::Vector3d p;
  gen::forward_kinematics(q, params, R.data(), p.data());
  return {R, p};
}

// Position and small-rotation derivative of the generated pose along one
// input, by central differences of generated forward_kinematics.
Eigen::Matrix<double, 6, 1> difference_column(Eigen::VectorXd q, Eigen::VectorXd params, bool of_joint,
                                              Eigen::Index index) {
  Eigen::VectorXd& x = of_joint ? q : params;
  const double x0 = x[index];
  x[index] = x0 + step;
  const Pose plus = generated_pose(q.data(), params.data());
  x[index] = x0 - step;
  const Pose minus = generated_pose(q.data(), params.data());
  x[index] = x0;
  const Pose centre = generated_pose(q.data(), params.data());
  Eigen::Matrix<double, 6, 1> column;
  column.head<3>() = (plus.position - minus.position) / (2 * step);
  const Eigen::Matrix3d w = (plus.rotation - minus.rotation) / (2 * step) * centre.rotation.transpose();
  column.tail<3>() << w(2, 1), w(0, 2), w(1, 0);
  return column;
}

TEST_CASE("sizes, names and nominal values describe the model") {
  const Model& model = robot();
  const std::vector<std::size_t> free = model.free_parameters();
  CHECK(gen::dof == static_cast<int>(model.dof()));
  CHECK(gen::parameter_count == static_cast<int>(free.size()));
  CHECK(gen::measurement_size == measurement_rows(measurement));
  CHECK(gen::Kinematics::parameter_count == gen::parameter_count);
  for (std::size_t c = 0; c < free.size(); ++c) {
    CHECK(gen::parameter_names[c] == model.parameters[free[c]].name);
    CHECK(gen::model_parameters[c] == model.parameters[free[c]].nominal);
  }
  for (std::size_t j = 0; j < model.dof(); ++j) {
    CHECK(gen::joint_is_revolute[j] == (model.joints[j].type == JointType::Revolute));
    CHECK(gen::joint_lower[j] == model.joints[j].lower);
    CHECK(gen::joint_upper[j] == model.joints[j].upper);
  }
}

TEST_CASE("generated pose equals the numeric forward kinematics") {
  for (const Point& p : random_points()) {
    const Eigen::Isometry3d expected = forward_kinematics(robot(), p.q, p.all_params);
    const Pose actual = generated_pose(p.q.data(), p.free_params.data());
    CHECK(max_abs(actual.rotation - expected.linear()) < exact_tolerance);
    CHECK(max_abs(actual.position - expected * robot().tool_point_or_origin()) < exact_tolerance);
    // The rotation may be skipped.
    Eigen::Vector3d position_only;
    gen::forward_kinematics(p.q.data(), p.free_params.data(), static_cast<double*>(nullptr), position_only.data());
    CHECK(max_abs(position_only - actual.position) <= same_chain_tolerance);
  }
}

TEST_CASE("flange pose: the numeric kinematics without a tool point; the tool point is flange + R tool_point") {
  // The same model with the tool point removed: its end frame is the flange.
  Model without_tool = robot();
  without_tool.tool_point.reset();
  const Eigen::Vector3d tool = robot().tool_point_or_origin();
  for (int i = 0; i < 3; ++i) CHECK(gen::tool_point[static_cast<std::size_t>(i)] == tool[i]);
  for (const Point& p : random_points()) {
    const Eigen::Isometry3d flange = forward_kinematics(without_tool, p.q, p.all_params);
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R;
    Eigen::Vector3d position;
    gen::flange_pose(p.q.data(), p.free_params.data(), R.data(), position.data());
    CHECK(max_abs(R - flange.linear()) < exact_tolerance);
    CHECK(max_abs(position - flange.translation()) < exact_tolerance);
    // A rigid tool: the tool point is the flange's origin moved by the
    // flange's rotation of the tool point's coordinates in that frame.
    const Pose tool_pose = generated_pose(p.q.data(), p.free_params.data());
    const Eigen::Vector3d tool_in_flange(gen::tool_point[0], gen::tool_point[1], gen::tool_point[2]);
    CHECK(max_abs(tool_pose.position - (position + R * tool_in_flange)) < exact_tolerance);
    CHECK(max_abs(tool_pose.rotation - R) <= same_chain_tolerance);
    // Prepared parameters, the rotation skipped, and the generic-code type.
    const gen::Prepared<double> prep = gen::prepare(p.free_params.data());
    Eigen::Vector3d prepared_position, kinematics_position;
    gen::flange_pose(p.q.data(), prep, static_cast<double*>(nullptr), prepared_position.data());
    gen::Kinematics::flange_pose(p.q.data(), p.free_params.data(), static_cast<double*>(nullptr),
                                 kinematics_position.data());
    CHECK(max_abs(prepared_position - position) < 1e-15);
    CHECK(max_abs(kinematics_position - position) <= same_chain_tolerance);
  }
}

TEST_CASE("generated joint Jacobian equals the analytic one and central differences") {
  for (const Point& p : random_points()) {
    Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> J(6, gen::dof);
    gen::joint_jacobian(p.q.data(), p.free_params.data(), J.data());
    CHECK(max_abs(J - joint_jacobian(robot(), p.q, p.all_params, Measurement::Pose)) < exact_tolerance);
    for (Eigen::Index j = 0; j < gen::dof; ++j)
      CHECK(max_abs(J.col(j) - difference_column(p.q, p.free_params, true, j)) < difference_tolerance);
    // The combined entry point gives the values of the two separate ones.
    Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> J_both(6, gen::dof);
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_both;
    Eigen::Vector3d position_both;
    gen::pose_and_joint_jacobian(p.q.data(), p.free_params.data(), R_both.data(), position_both.data(), J_both.data());
    const Pose pose = generated_pose(p.q.data(), p.free_params.data());
    CHECK(max_abs(J_both - J) <= same_chain_tolerance);
    CHECK(max_abs(R_both - pose.rotation) <= same_chain_tolerance);
    CHECK(max_abs(position_both - pose.position) <= same_chain_tolerance);
  }
}

TEST_CASE("generated measurement and identification Jacobian equal the numeric ones") {
  for (const Point& p : random_points()) {
    Eigen::VectorXd g(gen::measurement_size);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(gen::measurement_size,
                                                                              gen::parameter_count);
    gen::measure(p.q.data(), p.free_params.data(), g.data(), J.data());
    const MeasuredPose expected = measured_pose(robot(), p.q, p.all_params);
    CHECK(max_abs(g.head<3>() - expected.position) < exact_tolerance);
    if (measurement == Measurement::Pose) {
      // An independent rotation vector: Eigen's angle-axis of the rotation.
      const Eigen::AngleAxisd aa(expected.rotation);
      CHECK(max_abs(g.tail<3>() - aa.angle() * aa.axis()) < 1e-9);
    }
    CHECK(max_abs(J - free_columns(identification_jacobian(robot(), p.q, p.all_params, measurement))) <
          exact_tolerance);
    for (Eigen::Index c = 0; c < gen::parameter_count; ++c) {
      const auto column = difference_column(p.q, p.free_params, false, c);
      CHECK(max_abs(J.col(c) - column.head(gen::measurement_size)) < difference_tolerance);
    }
    // An entry the header calls zero at every pose is zero here, in the
    // generated Jacobian and in the numeric one and its differences.
    const Eigen::MatrixXd numeric = free_columns(identification_jacobian(robot(), p.q, p.all_params, measurement));
    for (Eigen::Index r = 0; r < gen::measurement_size; ++r)
      for (Eigen::Index c = 0; c < gen::parameter_count; ++c) {
        if (gen::identification_jacobian_nonzero[static_cast<std::size_t>(r * gen::parameter_count + c)]) continue;
        CHECK(J(r, c) == 0.0);
        CHECK(std::abs(numeric(r, c)) < exact_tolerance);
        CHECK(std::abs(difference_column(p.q, p.free_params, false, c)[r]) < difference_tolerance);
      }
    // Either output may be skipped, without changing the other.
    Eigen::VectorXd g_only(gen::measurement_size);
    gen::measure(p.q.data(), p.free_params.data(), g_only.data(), static_cast<double*>(nullptr));
    CHECK(max_abs(g_only - g) <= same_chain_tolerance);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_only(gen::measurement_size,
                                                                                   gen::parameter_count);
    gen::Kinematics::measure(p.q.data(), p.free_params.data(), static_cast<double*>(nullptr), J_only.data());
    CHECK(max_abs(J_only - J) <= same_chain_tolerance);
  }
}

TEST_CASE("the translations that open the chain have their zeros marked") {
  // T = Tx(a) Ty(b) Tz(c) ...: a leading translation moves the tool point
  // along its own base axis and no other, whatever follows, so its column
  // has two zero position rows and one that is 1. The table must say so:
  // these are the products the runtime's J^T J skips.
  const Model& model = robot();
  const std::vector<std::size_t> free = model.free_parameters();
  for (const Factor& f : model.factors) {
    if (f.kind != Factor::Kind::Parameter) break;
    if (f.motion.motion != Motion::Translation) break;
    const int axis = static_cast<int>(f.motion.axis);
    const auto c = std::find(free.begin(), free.end(), f.index) - free.begin();
    if (c == static_cast<std::ptrdiff_t>(free.size())) continue;  // fixed: no column
    for (int r = 0; r < 3; ++r)
      CHECK(gen::identification_jacobian_nonzero[static_cast<std::size_t>(r * gen::parameter_count + c)] == (r == axis));
  }
}

// The batch entry points differ from the single-pose functions only in
// their sines and cosines (a polynomial within 2 ulp of std::sin/cos, see
// test_codegen_properties), which moves results by a few 1e-16.
constexpr double batch_tolerance = 1e-13;

template <class T>
void check_batch_equals_single(double tolerance) {
  const std::vector<Point> points = random_points();
  // 19 poses: whole vectors of 2 or 4 poses and 1 or 3 left over.
  const int count = 19;
  std::vector<T> q, params;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < gen::dof; ++j) q.push_back(static_cast<T>(points[static_cast<std::size_t>(i)].q[j]));
  for (int c = 0; c < gen::parameter_count; ++c) params.push_back(static_cast<T>(points[0].free_params[c]));
  const int m = gen::measurement_size, p = gen::parameter_count, n = gen::dof;
  std::vector<T> R(9 * count), pos(3 * count), J_q(6 * n * count), g(m * count), J(m * p * count);
  gen::forward_kinematics_batch(count, q.data(), params.data(), R.data(), pos.data());
  gen::joint_jacobian_batch(count, q.data(), params.data(), J_q.data());
  gen::Kinematics::measure_batch(count, q.data(), params.data(), g.data(), J.data());
  std::vector<T> R_both(9 * count), pos_both(3 * count), J_both(6 * n * count);
  gen::Kinematics::pose_and_joint_jacobian_batch(count, q.data(), params.data(), R_both.data(), pos_both.data(),
                                                 J_both.data());
  std::vector<T> g_only(m * count), pos_only(3 * count), R_flange(9 * count), flange(3 * count);
  gen::flange_pose_batch(count, q.data(), params.data(), R_flange.data(), flange.data());
  gen::measure_batch(count, q.data(), params.data(), g_only.data(), static_cast<T*>(nullptr));
  gen::forward_kinematics_batch(count, q.data(), params.data(), static_cast<T*>(nullptr), pos_only.data());
  double worst = 0;
  const auto compare = [&](const T* batch, const T* single, int size) {
    for (int k = 0; k < size; ++k) worst = std::max(worst, std::abs(static_cast<double>(batch[k] - single[k])));
  };
  for (int i = 0; i < count; ++i) {
    T R1[9], pos1[3], J_q1[6 * gen::dof], g1[gen::measurement_size], J1[gen::measurement_size * gen::parameter_count + 1];
    T R_flange1[9], flange1[3];
    const T* qi = q.data() + i * n;
    gen::forward_kinematics(qi, params.data(), R1, pos1);
    gen::joint_jacobian(qi, params.data(), J_q1);
    gen::measure(qi, params.data(), g1, J1);
    gen::flange_pose(qi, params.data(), R_flange1, flange1);
    compare(R_flange.data() + 9 * i, R_flange1, 9);
    compare(flange.data() + 3 * i, flange1, 3);
    compare(R.data() + 9 * i, R1, 9);
    compare(pos.data() + 3 * i, pos1, 3);
    compare(pos_only.data() + 3 * i, pos1, 3);
    compare(J_q.data() + 6 * n * i, J_q1, 6 * n);
    compare(R_both.data() + 9 * i, R1, 9);
    compare(pos_both.data() + 3 * i, pos1, 3);
    compare(J_both.data() + 6 * n * i, J_q1, 6 * n);
    compare(g.data() + m * i, g1, m);
    compare(g_only.data() + m * i, g1, m);
    compare(J.data() + m * p * i, J1, m * p);
  }
  CHECK(worst < tolerance);
}

TEST_CASE("batch entry points equal the single-pose functions") {
  check_batch_equals_single<double>(batch_tolerance);
  // float rounds each operation to 6e-8 either way.
  check_batch_equals_single<float>(float_tolerance);
}

// Element by element (support::element_major), each output holds the same
// values as pose by pose, element e of pose i at [e * leading + i]: the same
// code computes them, so they are equal exactly. (Only the same function's:
// where the compiler contracts multiply-adds, as GCC does for C++ with FMA,
// two functions with different outputs may round a shared value
// differently.) With leading > count, the entries past the last pose are
// left as they were.
TEST_CASE("batch outputs element by element are the pose-by-pose ones, transposed") {
  const std::vector<Point> points = random_points();
  const int count = 19, leading = 21;  // whole vectors of poses and some left over
  std::vector<double> q;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < gen::dof; ++j) q.push_back(points[static_cast<std::size_t>(i)].q[j]);
  const double* params = points[0].free_params.data();
  const int m = gen::measurement_size, p = gen::parameter_count, n = gen::dof;
  const double untouched = -12345.0;
  const auto check_transposed = [&](const std::vector<double>& by_pose, const std::vector<double>& by_element,
                                    int elements) {
    int wrong = 0;
    for (int e = 0; e < elements; ++e) {
      for (int i = 0; i < count; ++i)
        if (by_element[static_cast<std::size_t>(e * leading + i)] != by_pose[static_cast<std::size_t>(i * elements + e)])
          ++wrong;
      for (int i = count; i < leading; ++i)
        if (by_element[static_cast<std::size_t>(e * leading + i)] != untouched) ++wrong;
    }
    CHECK(wrong == 0);
  };
  const auto by_element = [&](int elements) { return std::vector<double>(elements * leading, untouched); };
  const kinsynth::support::ElementMajor layout = kinsynth::support::element_major(leading);

  std::vector<double> g(m * count), J(m * p * count), g_e = by_element(m), J_e = by_element(m * p);
  gen::measure_batch(count, q.data(), params, g.data(), J.data());
  gen::Kinematics::measure_batch(count, q.data(), params, g_e.data(), J_e.data(), layout);
  check_transposed(g, g_e, m);
  check_transposed(J, J_e, m * p);
  std::vector<double> g_only(m * count), g_only_e = by_element(m);
  gen::measure_batch(count, q.data(), params, g_only.data(), static_cast<double*>(nullptr));
  gen::measure_batch(count, q.data(), params, g_only_e.data(), static_cast<double*>(nullptr), layout);
  check_transposed(g_only, g_only_e, m);

  std::vector<double> R(9 * count), pos(3 * count), J_q(6 * n * count);
  std::vector<double> R_e = by_element(9), pos_e = by_element(3), J_q_e = by_element(6 * n);
  gen::pose_and_joint_jacobian_batch(count, q.data(), params, R.data(), pos.data(), J_q.data());
  gen::pose_and_joint_jacobian_batch(count, q.data(), params, R_e.data(), pos_e.data(), J_q_e.data(), layout);
  check_transposed(R, R_e, 9);
  check_transposed(pos, pos_e, 3);
  check_transposed(J_q, J_q_e, 6 * n);
  std::vector<double> J_q_only_e = by_element(6 * n), R_fk_e = by_element(9), pos_fk_e = by_element(3);
  gen::joint_jacobian_batch(count, q.data(), params, J_q_only_e.data(), layout);
  check_transposed(J_q, J_q_only_e, 6 * n);
  std::vector<double> R_fk(9 * count), pos_fk(3 * count);
  gen::forward_kinematics_batch(count, q.data(), params, R_fk.data(), pos_fk.data());
  gen::forward_kinematics_batch(count, q.data(), params, R_fk_e.data(), pos_fk_e.data(), layout);
  check_transposed(R_fk, R_fk_e, 9);
  check_transposed(pos_fk, pos_fk_e, 3);

  std::vector<double> R_f(9 * count), flange(3 * count), R_f_e = by_element(9), flange_e = by_element(3);
  gen::flange_pose_batch(count, q.data(), params, R_f.data(), flange.data());
  gen::flange_pose_batch(count, q.data(), params, R_f_e.data(), flange_e.data(), layout);
  check_transposed(R_f, R_f_e, 9);
  check_transposed(flange, flange_e, 3);
}

#if defined(KINSYNTH_SUPPORT_WIDE_DISPATCH)
// In a build for SSE2 on a processor with AVX2, the batch entry points take
// four poses at a time in code compiled for AVX2 (evaluate_batch_wide),
// without fused multiply-adds: the same operations in the same order per
// lane as the two-lane code, so the same values in every bit, signs of zero
// included. Every output combination, both layouts, a batch of whole
// vectors and some left over, and one shorter than a vector.
template <unsigned Outputs, class Layout>
int wide_differences(int count, const std::vector<double>& q, const gen::Prepared<double>& prep, Layout layout) {
  const int m = gen::measurement_size, p = gen::parameter_count, n = gen::dof;
  int poses = count;
  if constexpr (Layout::by_element) poses = layout.leading;
  std::vector<double> out[2][6];
  for (auto& path : out) {
    path[0].assign(static_cast<std::size_t>(9 * poses), 0.0);
    path[1].assign(static_cast<std::size_t>(3 * poses), 0.0);
    path[2].assign(static_cast<std::size_t>(3 * poses), 0.0);
    path[3].assign(static_cast<std::size_t>(6 * n * poses), 0.0);
    path[4].assign(static_cast<std::size_t>(m * poses), 0.0);
    path[5].assign(static_cast<std::size_t>(m * p * poses), 0.0);
  }
  gen::detail::evaluate_batch<Outputs, double, Layout>(count, q.data(), prep, out[0][0].data(), out[0][1].data(),
                                                       out[0][2].data(), out[0][3].data(), out[0][4].data(),
                                                       out[0][5].data(), layout);
  gen::detail::evaluate_batch_wide<Outputs>(count, q.data(), prep, out[1][0].data(), out[1][1].data(),
                                            out[1][2].data(), out[1][3].data(), out[1][4].data(), out[1][5].data(),
                                            layout);
  int differing = 0;
  for (int k = 0; k < 6; ++k)
    for (std::size_t i = 0; i < out[0][k].size(); ++i)
      if (std::memcmp(&out[0][k][i], &out[1][k][i], sizeof(double)) != 0) ++differing;
  return differing;
}

TEST_CASE("the four-lane batch path gives the two-lane path's values bit for bit") {
  if (!kinsynth::support::wide_lanes_available()) {
    WARN_MESSAGE(false, "this processor has no AVX2: the four-lane batch path is not run here");
    return;
  }
  const std::vector<Point> points = random_points();
  std::vector<double> q;
  for (int i = 0; i < 19; ++i)
    for (int j = 0; j < gen::dof; ++j) q.push_back(points[static_cast<std::size_t>(i)].q[j]);
  const gen::Prepared<double> prep = gen::prepare(points[0].free_params.data());
  namespace support = kinsynth::support;
  const auto check_layout = [&](int count, auto layout) {
    CHECK(wide_differences<support::pose_outputs>(count, q, prep, layout) == 0);
    CHECK(wide_differences<support::pose | support::joint_jacobian>(count, q, prep, layout) == 0);
    CHECK(wide_differences<support::measurement | support::identification>(count, q, prep, layout) == 0);
  };
  for (int count : {19, 3}) {
    CAPTURE(count);
    check_layout(count, support::pose_major);
    check_layout(count, support::element_major(21));
  }
}
#endif

// Relative difference, with values below 1 compared absolutely.
double relative_difference(const double* a, const double* b, int size) {
  double worst = 0;
  for (int k = 0; k < size; ++k) worst = std::max(worst, std::abs(a[k] - b[k]) / std::max(1.0, std::abs(b[k])));
  return worst;
}

// Every function with params and with prepare(params) performs the same
// operations in the same order: only the compiler's contraction into fused
// multiply-adds could tell them apart, by rounding (1e-15 relative).
constexpr double prepared_tolerance = 1e-15;

TEST_CASE("prepared and unprepared calls agree to rounding") {
  const int n = gen::dof, m = gen::measurement_size, p = gen::parameter_count;
  for (const Point& point : random_points()) {
    const double* q = point.q.data();
    const double* params = point.free_params.data();
    const gen::Prepared<double> prepared = gen::prepare(params);
    double R[2][9], pos[2][3], J_q[2][6 * gen::dof], g[2][gen::measurement_size];
    double J[2][gen::measurement_size * gen::parameter_count + 1];
    gen::pose_and_joint_jacobian(q, params, R[0], pos[0], J_q[0]);
    gen::pose_and_joint_jacobian(q, prepared, R[1], pos[1], J_q[1]);
    CHECK(relative_difference(R[1], R[0], 9) <= prepared_tolerance);
    CHECK(relative_difference(pos[1], pos[0], 3) <= prepared_tolerance);
    CHECK(relative_difference(J_q[1], J_q[0], 6 * n) <= prepared_tolerance);
    gen::forward_kinematics(q, params, R[0], pos[0]);
    gen::forward_kinematics(q, prepared, R[1], pos[1]);
    CHECK(relative_difference(R[1], R[0], 9) <= prepared_tolerance);
    CHECK(relative_difference(pos[1], pos[0], 3) <= prepared_tolerance);
    gen::joint_jacobian(q, params, J_q[0]);
    gen::Kinematics::joint_jacobian(q, prepared, J_q[1]);
    CHECK(relative_difference(J_q[1], J_q[0], 6 * n) <= prepared_tolerance);
    gen::measure(q, params, g[0], J[0]);
    gen::Kinematics::measure(q, prepared, g[1], J[1]);
    CHECK(relative_difference(g[1], g[0], m) <= prepared_tolerance);
    CHECK(relative_difference(J[1], J[0], m * p) <= prepared_tolerance);
    gen::measure(q, prepared, g[1], static_cast<double*>(nullptr));
    CHECK(relative_difference(g[1], g[0], m) <= prepared_tolerance);
  }
  // The batch functions, over whole vectors of poses and some left over.
  const std::vector<Point> points = random_points();
  const int count = 19;
  std::vector<double> q;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < n; ++j) q.push_back(points[static_cast<std::size_t>(i)].q[j]);
  const double* params = points[0].free_params.data();
  const gen::Prepared<double> prepared = gen::prepare(params);
  std::vector<double> R[2], pos[2], J_q[2], g[2], J[2];
  for (int k = 0; k < 2; ++k) {
    R[k].resize(9 * count);
    pos[k].resize(3 * count);
    J_q[k].resize(6 * n * count);
    g[k].resize(m * count);
    J[k].resize(m * p * count + 1);
  }
  gen::pose_and_joint_jacobian_batch(count, q.data(), params, R[0].data(), pos[0].data(), J_q[0].data());
  gen::pose_and_joint_jacobian_batch(count, q.data(), prepared, R[1].data(), pos[1].data(), J_q[1].data());
  gen::measure_batch(count, q.data(), params, g[0].data(), J[0].data());
  gen::Kinematics::measure_batch(count, q.data(), prepared, g[1].data(), J[1].data());
  CHECK(relative_difference(R[1].data(), R[0].data(), 9 * count) <= prepared_tolerance);
  CHECK(relative_difference(pos[1].data(), pos[0].data(), 3 * count) <= prepared_tolerance);
  CHECK(relative_difference(J_q[1].data(), J_q[0].data(), 6 * n * count) <= prepared_tolerance);
  CHECK(relative_difference(g[1].data(), g[0].data(), m * count) <= prepared_tolerance);
  CHECK(relative_difference(J[1].data(), J[0].data(), m * p * count) <= prepared_tolerance);
  gen::forward_kinematics_batch(count, q.data(), prepared, R[1].data(), pos[1].data());
  CHECK(relative_difference(R[1].data(), R[0].data(), 9 * count) <= prepared_tolerance);
  gen::joint_jacobian_batch(count, q.data(), prepared, J_q[1].data());
  CHECK(relative_difference(J_q[1].data(), J_q[0].data(), 6 * n * count) <= prepared_tolerance);
  gen::measure_batch(count, q.data(), prepared, g[1].data(), static_cast<double*>(nullptr));
  CHECK(relative_difference(g[1].data(), g[0].data(), m * count) <= prepared_tolerance);
}

// prepared_model_parameters is computed at compile time with the polynomial sine and
// cosine (within 2 ulp of the library's, test_codegen_properties): the pose
// moves by a few ulp of the link lengths at most.
TEST_CASE("the compile-time prepared nominal parameters equal prepare(nominal)") {
  static_assert(sizeof(gen::prepared_model_parameters) == sizeof(gen::Prepared<double>));
  const gen::Prepared<double> prepared = gen::prepare(gen::model_parameters.data());
  for (const Point& point : random_points()) {
    double R[2][9], pos[2][3], J_q[2][6 * gen::dof];
    gen::pose_and_joint_jacobian(point.q.data(), prepared, R[0], pos[0], J_q[0]);
    gen::pose_and_joint_jacobian(point.q.data(), gen::prepared_model_parameters, R[1], pos[1], J_q[1]);
    CHECK(relative_difference(R[1], R[0], 9) <= 1e-14);
    CHECK(relative_difference(pos[1], pos[0], 3) <= 1e-14);
    CHECK(relative_difference(J_q[1], J_q[0], 6 * gen::dof) <= 1e-14);
  }
}

TEST_CASE("the float instantiation agrees with the double kinematics") {
  for (const Point& p : random_points()) {
    const Eigen::VectorXf q = p.q.cast<float>();
    const Eigen::VectorXf params = p.free_params.cast<float>();
    Eigen::Matrix<float, 3, 3, Eigen::RowMajor> R;
    Eigen::Vector3f position;
    gen::forward_kinematics(q.data(), params.data(), R.data(), position.data());
    const Eigen::Isometry3d expected = forward_kinematics(robot(), p.q, p.all_params);
    CHECK(max_abs(R.cast<double>() - expected.linear()) < float_tolerance);
    CHECK(max_abs(position.cast<double>() - expected * robot().tool_point_or_origin()) < float_tolerance);

    Eigen::Matrix<float, 6, Eigen::Dynamic, Eigen::RowMajor> J_q(6, gen::dof);
    gen::joint_jacobian(q.data(), gen::prepare(params.data()), J_q.data());
    CHECK(max_abs(J_q.cast<double>() - joint_jacobian(robot(), p.q, p.all_params, Measurement::Pose)) <
          float_tolerance);

    Eigen::VectorXf g(gen::measurement_size);
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(gen::measurement_size,
                                                                             gen::parameter_count);
    gen::measure(q.data(), params.data(), g.data(), J.data());
    CHECK(max_abs(g.head<3>().cast<double>() - expected * robot().tool_point_or_origin()) < float_tolerance);
    CHECK(max_abs(J.cast<double>() -
                  free_columns(identification_jacobian(robot(), p.q, p.all_params, measurement))) < float_tolerance);
  }
}

}  // namespace
}  // namespace kinsynth
