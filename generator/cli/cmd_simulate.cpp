// kinsynth simulate MODEL --out FILE: measurements of a simulated arm whose
// geometry is off nominal, to try identification without a rig.
#include <cmath>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/data_options.hpp"
#include "cli/model_argument.hpp"
#include "cli/option_values.hpp"
#include "cli/output_file.hpp"
#include "cli/placement_text.hpp"
#include "cli/quantity_list.hpp"
#include "estimation/axis_experiment.hpp"
#include "estimation/calibration.hpp"
#include "estimation/experiment_design.hpp"
#include "io/measurement_file.hpp"
#include "estimation/pose_inversion.hpp"
#include "estimation/simulation.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"

namespace kinsynth::cli {
namespace {

struct SimulateOptions {
  ModelArgument model;
  std::string out, truth_out, plan, measure = "position", noise = "0.05mm", orientation_noise, placement, tool_point;
  std::string length_error = "1mm", angle_error = "0.05deg";
  std::string units, orientation = "rotation-vector";
  bool point_ids = false, inverse_poses = false;
  int configurations = 0, per_axis = 0, axes = 0;
  int max_configurations = 100000;
  std::uint64_t seed = 1;
  bool force = false;
};

void run(const SimulateOptions& o) {
  require_distinct_outputs({{"--out", o.out}, {"--truth-out", o.truth_out}});
  Model model = load_model_argument(o.model);
  if (!o.tool_point.empty()) model.tool_point = parse_point(o.tool_point, "--tool-point");
  const auto rig = parse_measurement_name(o.measure);
  if (!rig)
    throw CommandError("--measure: unknown measurement '" + o.measure +
                       "' (expected position, pose, relative-position or relative-pose)");
  const Measurement kind = observed_quantity(*rig);
  if (is_relative(*rig) && o.placement.empty())
    throw CommandError("--measure " + o.measure +
                       ": give the measuring system's place with --placement x,y,z,rx,ry,rz (the robot base in the "
                       "measuring frame, e.g. 1.2m,-0.4m,0.3m,0deg,0deg,145deg)");
  if (!is_relative(*rig) && !o.placement.empty())
    throw CommandError("--placement: only for --measure relative-position or relative-pose");
  const std::optional<BlockValues> placement =
      o.placement.empty() ? std::nullopt : std::optional<BlockValues>(parse_placement(o.placement, "--placement"));
  MeasurementNoise noise;
  noise.position = parse_single_quantity(o.noise, Motion::Translation, "--noise");
  noise.orientation = noise.position;  // radians, as many as the position's metres
  if (!o.orientation_noise.empty()) {
    if (kind != Measurement::Pose)
      throw CommandError("--orientation-noise: the rig measures positions only (--measure pose or relative-pose)",
                         {.option = "--orientation-noise", .value = o.orientation_noise});
    noise.orientation = parse_single_quantity(o.orientation_noise, Motion::Rotation, "--orientation-noise");
  }
  if (!(noise.position >= 0) || !(noise.orientation >= 0))
    throw CommandError("--noise, --orientation-noise: must not be negative");
  const double length_error = parse_single_quantity(o.length_error, Motion::Translation, "--length-error");
  const double angle_error = parse_single_quantity(o.angle_error, Motion::Rotation, "--angle-error");
  if ((o.configurations > 0) + (o.per_axis > 0) + (o.axes > 0) + !o.plan.empty() != 1)
    throw CommandError("choose one plan: --configurations N (random), --per-axis n (D-optimal product), --axes n "
                       "(one joint at a time) or --plan FILE");
  if (o.configurations > o.max_configurations)
    throw CommandError(fmt::format("--configurations {}: more than --max-configurations {}", o.configurations,
                                   o.max_configurations));
  if (o.per_axis > 0 &&
      !product_plan_size(std::vector<std::size_t>(model.dof(), static_cast<std::size_t>(o.per_axis)), o.max_configurations))
    throw CommandError(fmt::format("--per-axis {}: the product plan has {}^{} = {:.3g} configurations, more than "
                                   "--max-configurations {}",
                                   o.per_axis, o.per_axis, model.dof(),
                                   std::pow(static_cast<double>(o.per_axis), static_cast<double>(model.dof())),
                                   o.max_configurations));
  std::mt19937_64 rng(o.seed);
  const Eigen::VectorXd truth = perturbed_parameters(model, length_error, angle_error, rng);
  Eigen::MatrixXd plan;
  if (o.configurations > 0) plan = random_configurations(model, o.configurations, rng);
  if (o.axes > 0) plan = axis_experiment_plan(model, o.axes);
  if (o.per_axis > 0) {
    std::vector<std::vector<double>> per_joint;
    for (const Joint& j : model.joints) per_joint.push_back(optimal_axis_readings(j.type, o.per_axis, j.lower, j.upper));
    plan = product_plan(per_joint, o.max_configurations);
  }
  if (!o.plan.empty()) plan = load_configurations(model, o.plan);
  if (o.inverse_poses && kind != Measurement::Pose)
    throw CommandError("--inverse-poses: the rig measures positions only (--measure pose or relative-pose)");
  MeasurementTable table;
  table.kind = kind;
  // The rig measures M p: the truth is the robot with the measuring frame's
  // block in front, at the given placement.
  const Model rigged = placement ? with_measuring_frame(model, *placement) : model;
  Eigen::VectorXd rigged_truth = rigged.nominal_parameters();
  rigged_truth.head(truth.size()) = truth;
  if (o.inverse_poses) {
    // A camera on the flange: its noise is that of the target's pose in the
    // camera's frame, the inverse of the rig's.
    table.observations = noise_free_observations(rigged, kind, plan, rigged_truth);
    invert_poses(table.observations);
    add_measurement_noise(table.observations, kind, noise, rng);
  } else {
    table.observations = simulate_observations(rigged, kind, plan, rigged_truth, noise, rng);
  }
  const std::string noise_text =
      kind == Measurement::Pose
          ? fmt::format("{} m, {} rad", format_number(noise.position), format_number(noise.orientation))
          : fmt::format("{} m", format_number(noise.position));
  const std::string comment = fmt::format("simulated {} measurements of {}: noise {}, seed {}{}", plan.cols(),
                                          model.name.empty() ? "the model" : model.name, noise_text, o.seed,
                                          o.inverse_poses ? "; inverse poses (the measuring frame in the end frame)" : "");
  MeasurementLayout layout;
  layout.units = measurement_format({.units = o.units, .columns = ""}).units;
  if (o.orientation != "rotation-vector" && o.orientation != "quaternion")
    throw CommandError("--orientation: '" + o.orientation + "' is not a form; use rotation-vector or quaternion");
  layout.quaternions = o.orientation == "quaternion";
  if (layout.quaternions && kind != Measurement::Pose)
    throw CommandError("--orientation quaternion: only pose measurements have an orientation");
  layout.point_ids = o.point_ids;
  write_output_file(o.out, format_measurements(model, table, comment, layout), o.force);
  std::cout << fmt::format("wrote {} {} measurements to {}\n", plan.cols(), o.measure, o.out);
  if (o.axes > 0) {
    // Joints whose limits exclude zero rest elsewhere while another moves.
    const Eigen::VectorXd rest = axis_experiment_rest(model);
    for (std::size_t j = 0; j < model.dof(); ++j)
      if (rest[static_cast<Eigen::Index>(j)] != 0.0)
        std::cout << fmt::format("{} rests at {} (the middle of its limits, which exclude 0) while the others move\n",
                                 model.joints[j].variable, format_number(rest[static_cast<Eigen::Index>(j)]));
  }
  if (!o.truth_out.empty()) {
    Model true_model = model;
    for (std::size_t i = 0; i < true_model.parameters.size(); ++i)
      true_model.parameters[i].nominal = truth[static_cast<Eigen::Index>(i)];
    std::string text = print_model(true_model);
    if (placement) text += "# placement: " + format_placement(*placement) + "\n";
    write_output_file(o.truth_out, text, o.force);
    std::cout << "wrote the simulated arm's true parameters to " << o.truth_out << "\n";
  }
}

void bind_options(CommandBuilder& cmd, SimulateOptions& o) {
  cmd.bind({{"--out", &o.out}, {"--truth-out", &o.truth_out}, {"--tool-point", &o.tool_point},
             {"--measure", &o.measure}, {"--placement", &o.placement}, {"--configurations", &o.configurations},
             {"--per-axis", &o.per_axis}, {"--axes", &o.axes}, {"--plan", &o.plan},
             {"--max-configurations", &o.max_configurations},
             {"--noise", &o.noise}, {"--orientation-noise", &o.orientation_noise}, {"--length-error", &o.length_error}, {"--angle-error", &o.angle_error},
             {"--seed", &o.seed}, {"--units", &o.units}, {"--orientation", &o.orientation},
             {"--point-ids", &o.point_ids}, {"--inverse-poses", &o.inverse_poses}, {"--force", &o.force}});
  bind_model_argument(cmd, o.model);
}

}  // namespace

void register_simulate(CLI::App& app) { add_command(app, "simulate", bind_options, run); }

}  // namespace kinsynth::cli
