// kinsynth plan MODEL: D-optimal measurement plans (paper section 6).
#include <iostream>
#include <memory>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/option_values.hpp"
#include "estimation/axis_radius.hpp"
#include "estimation/experiment_design.hpp"
#include "estimation/least_squares.hpp"

namespace kinsynth::cli {
namespace {

struct PlanOptions {
  std::string model;
  int per_axis = 4;
  std::string measure = "position";
  std::string sigma = "0.2mm";
  int max_configurations = 20000;
};

std::string readings_text(const std::vector<double>& q, JointType type) {
  std::string out;
  for (double v : q) {
    if (!out.empty()) out += ", ";
    out += type == JointType::Revolute ? fmt::format("{:.1f}", v * 180 / std::numbers::pi) : fmt::format("{:.4f}", v);
  }
  return out + (type == JointType::Revolute ? " deg" : " m");
}

void run(const PlanOptions& o) {
  const Model model = load_model_argument(o.model);
  if (o.per_axis < 2) throw CommandError("--per-axis: at least 2 readings per joint, got " + std::to_string(o.per_axis));
  const Measurement m = parse_pose_or_position(o.measure, "--measure");
  const double sigma = parse_single_quantity(o.sigma, Motion::Translation, "--sigma");
  if (!(sigma > 0)) throw CommandError("--sigma: must be positive, e.g. 0.2mm");

  const auto n = static_cast<Eigen::Index>(model.dof());
  Eigen::VectorXd reference(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    reference[j] = 0.5 * (joint.lower + joint.upper);
  }
  std::cout << fmt::format("== Axis plans, {} readings per joint (paper 6.1), sigma = {:.3g} mm\n", o.per_axis, sigma * 1e3);
  std::vector<std::vector<double>> optimal, uniform;
  for (std::size_t j = 0; j < model.dof(); ++j) {
    const Joint& joint = model.joints[j];
    optimal.push_back(optimal_axis_readings(joint.type, o.per_axis, joint.lower, joint.upper));
    uniform.push_back(uniform_axis_readings(o.per_axis, joint.lower, joint.upper));
    std::cout << fmt::format("{}: D-optimal  {}\n{}  uniform    {}\n", joint.variable, readings_text(optimal.back(), joint.type),
                             std::string(joint.variable.size(), ' '), readings_text(uniform.back(), joint.type));
    // r of eq. (25) at the reference configuration (joint values at mid-range).
    const double r = joint.type == JointType::Revolute ? tool_point_axis_radius(model, j, reference) : 0.0;
    if (joint.type == JointType::Revolute && r < 1e-9) {
      std::cout << "    the tool point lies on this axis: its direction cannot be identified from the tool point\n";
      continue;
    }
    const double e_opt = axis_orientation_error(joint.type, optimal.back(), r, sigma);
    const double e_uni = axis_orientation_error(joint.type, uniform.back(), r, sigma);
    std::cout << fmt::format("    axis direction error eps_w: {:.3g} mrad (D-optimal) vs {:.3g} mrad (uniform): {:.2f}x lower{}\n",
                             e_opt * 1e3, e_uni * 1e3, e_uni / e_opt,
                             joint.type == JointType::Revolute ? fmt::format(", radius {:.3f} m", r) : "");
  }

  double count = 1;
  for (const auto& s : optimal) count *= static_cast<double>(s.size());
  std::cout << fmt::format("\n== Product plan for the geometric parameters (paper 6.2): {:.0f} configurations\n", count);
  if (count > o.max_configurations) {
    std::cout << fmt::format("more than --max-configurations = {}: use fewer readings per joint\n", o.max_configurations);
    return;
  }
  try {
    const Eigen::VectorXd s_opt = parameter_covariance(model, m, product_plan(optimal), sigma).diagonal().cwiseSqrt();
    const Eigen::VectorXd s_uni = parameter_covariance(model, m, product_plan(uniform), sigma).diagonal().cwiseSqrt();
    std::cout << "predicted standard deviation of each estimated parameter (eq. 28):\n";
    const std::vector<std::size_t> free = model.free_parameters();
    for (std::size_t c = 0; c < free.size(); ++c) {
      const Parameter& p = model.parameters[free[c]];
      const bool length = p.motion.motion == Motion::Translation;
      const auto i = static_cast<Eigen::Index>(c);
      std::cout << fmt::format("  {:<6} {:>10.4g} {} (D-optimal)  {:>10.4g} {} (uniform)  {:.2f}x\n", p.name,
                               s_opt[i] * (length ? 1e3 : 1e3), length ? "mm  " : "mrad", s_uni[i] * 1e3,
                               length ? "mm  " : "mrad", s_uni[i] / s_opt[i]);
    }
  } catch (const std::invalid_argument& e) {
    std::cout << "no covariance: " << e.what()
              << ";\nthe model has redundant parameters: plan for a reduced model (kinsynth synthesize) instead\n";
  }
}

}  // namespace

void register_plan(CLI::App& app) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "D-optimal measurement plans per axis and for the geometric parameters");
  cmd->add_option("MODEL", opt->model, "model file (.kin) or built-in robot name")->required();
  cmd->add_option("--per-axis", opt->per_axis, "readings per joint (default 4)");
  cmd->add_option("--measure", opt->measure, "what is measured of the tool: position (default) or pose");
  cmd->add_option("--sigma", opt->sigma, "measurement noise per coordinate (default 0.2mm)");
  cmd->add_option("--max-configurations", opt->max_configurations, "largest product plan to evaluate (default 20000)");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace kinsynth::cli
