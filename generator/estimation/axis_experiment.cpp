#include "estimation/axis_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "error/error.hpp"
#include "estimation/experiment_design.hpp"
#include "kinematics/block_decomposition.hpp"
#include "model/notation.hpp"

namespace kinsynth {

Eigen::VectorXd axis_experiment_rest(const Model& model) {
  Eigen::VectorXd rest(static_cast<Eigen::Index>(model.dof()));
  for (std::size_t j = 0; j < model.dof(); ++j) {
    const Joint& joint = model.joints[j];
    // The midpoint as the decimal it is (-1.57 for [-3.07, -0.07], not
    // -1.5699999999999998).
    rest[static_cast<Eigen::Index>(j)] =
        joint.lower <= 0 && joint.upper >= 0 ? 0.0 : tidy_computed(0.5 * (joint.lower + joint.upper));
  }
  return rest;
}

Eigen::MatrixXd axis_experiment_plan(const Model& model, int readings) {
  const auto n = static_cast<Eigen::Index>(model.dof());
  const Eigen::VectorXd rest = axis_experiment_rest(model);
  Eigen::MatrixXd plan = rest.replicate(1, n * readings);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const std::vector<double> q = optimal_axis_readings(joint.type, readings, joint.lower, joint.upper);
    for (int i = 0; i < readings; ++i) plan(j, j * readings + i) = q[static_cast<std::size_t>(i)];
  }
  return plan;
}

namespace {

constexpr double same_reading = 1e-12;

// The value most columns of `row` hold (within same_reading), ties to the
// one nearest zero.
double most_frequent(const Eigen::RowVectorXd& row) {
  std::vector<double> v(row.data(), row.data() + row.size());
  std::sort(v.begin(), v.end());
  double best = 0;
  std::size_t best_count = 0;
  for (std::size_t start = 0; start < v.size();) {
    std::size_t end = start + 1;
    while (end < v.size() && v[end] - v[start] <= same_reading) ++end;
    const std::size_t count = end - start;
    if (count > best_count || (count == best_count && std::abs(v[start]) < std::abs(best))) {
      best = v[start];
      best_count = count;
    }
    start = end;
  }
  return best;
}

}  // namespace

AxisExperiment identify_axes(const Model& model, const Observations& obs) {
  const std::size_t n = model.dof();
  if (n == 0) throw InputError("the model has no joints: an axis experiment identifies joint axes");
  std::vector<AxisObservations> per_joint(n);
  std::vector<std::vector<Eigen::Vector3d>> points(n);
  for (std::size_t j = 0; j < n; ++j) per_joint[j].type = model.joints[j].type;
  auto add = [&](std::size_t joint, Eigen::Index i) {
    per_joint[joint].q.push_back(obs.configurations(static_cast<Eigen::Index>(joint), i));
    points[joint].push_back(obs.measured.col(i).head<3>());
  };
  if (obs.configurations.rows() != static_cast<Eigen::Index>(n))
    throw InputError("the measurements hold " + std::to_string(obs.configurations.rows()) + " joint values, the model " +
                     std::to_string(n) + " joints");
  AxisExperiment out;
  out.rest = Eigen::VectorXd::Zero(obs.configurations.rows());
  for (Eigen::Index j = 0; j < obs.configurations.rows(); ++j) out.rest[j] = most_frequent(obs.configurations.row(j));
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    int moving = -1;
    for (Eigen::Index j = 0; j < obs.configurations.rows(); ++j) {
      if (std::abs(obs.configurations(j, i) - out.rest[j]) <= same_reading) continue;
      if (moving >= 0)
        throw InputError("measurement " + std::to_string(i + 1) + " moves both " +
                         model.joints[static_cast<std::size_t>(moving)].variable + " and " +
                         model.joints[static_cast<std::size_t>(j)].variable +
                         ": an axis experiment moves one joint at a time, the others at rest (read from the data: " +
                         format_joint_values(model, out.rest) + ")");
      moving = static_cast<int>(j);
    }
    if (moving >= 0) {
      add(static_cast<std::size_t>(moving), i);
    } else {
      // The rest configuration is a reading of every axis at once.
      for (std::size_t j = 0; j < n; ++j) add(j, i);
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    AxisObservations& a = per_joint[j];
    if (a.q.size() < 3)
      throw InputError("joint " + model.joints[j].variable + " moves in " + std::to_string(a.q.size()) +
                       " measurements; its axis needs at least three");
    a.points.resize(3, static_cast<Eigen::Index>(points[j].size()));
    for (std::size_t k = 0; k < points[j].size(); ++k) a.points.col(static_cast<Eigen::Index>(k)) = points[j][k];
    const Eigen::Vector3d mean = a.points.rowwise().mean();
    a.radius_guess = std::sqrt((a.points.colwise() - mean).colwise().squaredNorm().mean());
    const std::string& variable = model.joints[j].variable;
    if (a.radius_guess < 1e-6)
      throw InputError("the tool point does not move with " + variable +
                       (a.type == JointType::Revolute ? ": it lies on that axis, which it cannot identify"
                                                                 : ", which a prismatic joint must do"));
    IdentifiedAxis axis = identify_axis(a);
    // The motion must stand out of the noise: a circle or line fitted to
    // points that only scatter has a radius (travel) of the order of the
    // scatter itself, and its direction is arbitrary. The fit residual
    // estimates the noise; the direction's error is about residual/motion
    // radians, so a motion below min_motion_to_noise times the residual is
    // refused (a genuine motion is hundreds of times the noise).
    const double motion = a.type == JointType::Revolute ? axis.radius : a.radius_guess;
    if (!(motion >= min_motion_to_noise * axis.rms_residual))
      throw InputError(
          "the tool point's motion with " + variable + " (" +
          (a.type == JointType::Revolute ? "circle radius " : "spread ") + std::to_string(motion * 1e3) +
          " mm) is within the noise of its fit (rms " + std::to_string(axis.rms_residual * 1e3) +
          " mm): the measurements do not determine its axis; does the tool point lie on it?");
    out.axes.push_back(axis);
  }
  // The tool point at rest, from the first axis's fit at its rest reading.
  const IdentifiedAxis& first = out.axes.front();
  const Eigen::Vector3d home =
      first.frame * (first.scale * axis_image(per_joint.front().type, out.rest[0], per_joint.front().radius_guess));
  out.model = model_from_axes(out.axes, model, home, out.rest,
                              model.name.empty() ? "identified" : model.name + "_identified");
  return out;
}

}  // namespace kinsynth
