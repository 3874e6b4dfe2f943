#include "estimation/axis_experiment.hpp"

#include <cmath>
#include <stdexcept>

#include "error/error.hpp"
#include "estimation/experiment_design.hpp"

namespace kinsynth {

Eigen::MatrixXd axis_experiment_plan(const Model& model, int readings) {
  const auto n = static_cast<Eigen::Index>(model.dof());
  Eigen::MatrixXd plan = Eigen::MatrixXd::Zero(n, n * readings);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.lower > 0 || joint.upper < 0)
      throw InputError("axis experiment: zero is outside the limits of " + joint.variable +
                       ", but the other joints rest at zero while one moves");
    const std::vector<double> q = optimal_axis_readings(joint.type, readings, joint.lower, joint.upper);
    for (int i = 0; i < readings; ++i) plan(j, j * readings + i) = q[static_cast<std::size_t>(i)];
  }
  return plan;
}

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
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    int moving = -1;
    for (Eigen::Index j = 0; j < obs.configurations.rows(); ++j) {
      if (std::abs(obs.configurations(j, i)) <= 1e-12) continue;
      if (moving >= 0)
        throw InputError("measurement " + std::to_string(i + 1) + " moves both " +
                         model.joints[static_cast<std::size_t>(moving)].variable + " and " +
                         model.joints[static_cast<std::size_t>(j)].variable +
                         ": an axis experiment moves one joint at a time, the others at zero");
      moving = static_cast<int>(j);
    }
    if (moving >= 0) {
      add(static_cast<std::size_t>(moving), i);
    } else {
      // The zero configuration is a reading of every axis at once.
      for (std::size_t j = 0; j < n; ++j) add(j, i);
    }
  }
  AxisExperiment out;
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
  // The tool point at zero, from the first axis's fit at q = 0.
  const IdentifiedAxis& first = out.axes.front();
  const Eigen::Vector3d home =
      first.frame * (first.scale * axis_image(per_joint.front().type, 0.0, per_joint.front().radius_guess));
  out.model = model_from_axes(out.axes, model, home, model.name.empty() ? "identified" : model.name + "_identified");
  return out;
}

}  // namespace kinsynth
