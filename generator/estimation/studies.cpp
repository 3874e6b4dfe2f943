#include "estimation/studies.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "analysis/seeded_random.hpp"
#include "estimation/axis_identification.hpp"
#include "estimation/experiment_design.hpp"
#include "estimation/least_squares.hpp"
#include "estimation/simulation.hpp"
#include "kinsynth/runtime/so3.hpp"

namespace kinsynth {
namespace {

// RMS orientation error of the identified axis over simulated runs: the
// whole rotation vector of R_true^T R_est for a revolute joint (all three
// directions enter eq. 27), the tilt of the line for a prismatic one (the
// rotation about the line is not observed).
double simulated_axis_error(JointType type, const std::vector<double>& q, const AxisStudyOptions& o, std::mt19937_64& rng) {
  // A true axis frame away from the identity, so nothing hides in zeros.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -0.2, 0.5);
  double sum = 0;
  for (int run = 0; run < o.runs; ++run) {
    AxisObservations obs;
    obs.type = type;
    obs.q = q;
    obs.radius_guess = o.radius;
    obs.points.resize(3, static_cast<Eigen::Index>(q.size()));
    for (std::size_t i = 0; i < q.size(); ++i)
      obs.points.col(static_cast<Eigen::Index>(i)) =
          R * axis_image(type, q[i], o.radius) + t + o.sigma * draw_normal_vector(rng);
    const IdentifiedAxis a = identify_axis(obs);
    if (type == JointType::Revolute) {
      sum += runtime::so3::log(R.transpose() * a.frame.linear()).squaredNorm();
    } else {
      const double c = std::clamp(R.col(2).dot(a.frame.linear().col(2)), -1.0, 1.0);
      sum += std::acos(c) * std::acos(c);
    }
  }
  return std::sqrt(sum / o.runs);
}

}  // namespace

std::vector<AxisStudyRow> axis_plan_study(const AxisStudyOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<AxisStudyRow> rows;
  for (int n = o.first; n <= o.last; ++n) {
    AxisStudyRow r;
    r.n = n;
    const auto rk = uniform_axis_readings(JointType::Revolute, n, o.revolute_lower, o.revolute_upper);
    const auto rp = optimal_axis_readings(JointType::Revolute, n, o.revolute_lower, o.revolute_upper);
    const auto pk = uniform_axis_readings(JointType::Prismatic, n, o.prismatic_lower, o.prismatic_upper);
    const auto pp = optimal_axis_readings(JointType::Prismatic, n, o.prismatic_lower, o.prismatic_upper);
    r.revolute_known = axis_orientation_error(JointType::Revolute, rk, o.radius, o.sigma);
    r.revolute_proposed = axis_orientation_error(JointType::Revolute, rp, o.radius, o.sigma);
    r.prismatic_known = axis_orientation_error(JointType::Prismatic, pk, 0, o.sigma);
    r.prismatic_proposed = axis_orientation_error(JointType::Prismatic, pp, 0, o.sigma);
    if (o.runs > 0) {
      r.revolute_known_sim = simulated_axis_error(JointType::Revolute, rk, o, rng);
      r.revolute_proposed_sim = simulated_axis_error(JointType::Revolute, rp, o, rng);
      r.prismatic_known_sim = simulated_axis_error(JointType::Prismatic, pk, o, rng);
      r.prismatic_proposed_sim = simulated_axis_error(JointType::Prismatic, pp, o, rng);
    }
    rows.push_back(r);
  }
  return rows;
}

Section7Plans section7_plans() {
  constexpr double deg = std::numbers::pi / 180;
  Section7Plans p;
  p.known = product_plan({{0, 30 * deg, 60 * deg, 90 * deg}, {0, 30 * deg, 60 * deg, 90 * deg}});
  const Eigen::MatrixXd once = product_plan({{90 * deg, -90 * deg}, {90 * deg, -90 * deg}});
  p.proposed.resize(2, 16);
  for (int k = 0; k < 4; ++k) p.proposed.middleCols(4 * k, 4) = once;
  return p;
}

ScaraStudy scara_plan_study(const Model& m, const ScaraStudyOptions& o) {
  const Section7Plans plans = section7_plans();
  const Eigen::MatrixXd& known = plans.known;
  const Eigen::MatrixXd& proposed = plans.proposed;

  ScaraStudy s;
  const std::vector<std::size_t> free = m.free_parameters();
  for (std::size_t p : free) {
    s.names.push_back(m.parameters[p].name);
    s.robot_parameter.push_back(m.parameters[p].role != ParameterRole::Base);
  }
  s.predicted_known = parameter_covariance(m, Measurement::Position, known, o.sigma).diagonal().cwiseSqrt();
  s.predicted_proposed = parameter_covariance(m, Measurement::Position, proposed, o.sigma).diagonal().cwiseSqrt();
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::VectorXd sums[4];
  for (auto& v : sums) v = Eigen::VectorXd::Zero(n);
  std::mt19937_64 rng(o.seed);
  for (int run = 0; run < o.runs; ++run) {
    // Both plans see the same true errors in a run (1 mm, 1 mrad spread).
    const Eigen::VectorXd truth = perturbed_parameters(m, 1e-3, 1e-3, rng);
    for (int which = 0; which < 2; ++which) {
      const Eigen::MatrixXd& plan = which == 0 ? known : proposed;
      Observations obs = simulate_observations(m, Measurement::Position, plan, truth, o.sigma, rng);
      const EstimationSummary plain = estimate_parameters(m, Measurement::Position, obs);
      obs.measured.colwise() += o.offset;  // the same noise, plus the constant offset
      const EstimationSummary shifted = estimate_parameters(m, Measurement::Position, obs);
      for (Eigen::Index c = 0; c < n; ++c) {
        const auto p = static_cast<Eigen::Index>(free[static_cast<std::size_t>(c)]);
        const double e = plain.parameters[p] - truth[p];
        sums[which][c] += e * e;
        const double change = shifted.parameters[p] - plain.parameters[p];
        const double e_off = e + change;
        sums[2 + which][c] += e_off * e_off;
        if (s.robot_parameter[static_cast<std::size_t>(c)])
          s.largest_robot_change = std::max(s.largest_robot_change, std::abs(change));
        else
          s.base_change[m.parameters[static_cast<std::size_t>(p)].motion.axis == Axis::X ? 0 : 1] +=
              change / (2.0 * o.runs);
      }
    }
  }
  s.rms_known = (sums[0] / o.runs).cwiseSqrt();
  s.rms_proposed = (sums[1] / o.runs).cwiseSqrt();
  s.rms_known_offset = (sums[2] / o.runs).cwiseSqrt();
  s.rms_proposed_offset = (sums[3] / o.runs).cwiseSqrt();
  return s;
}

}  // namespace kinsynth
