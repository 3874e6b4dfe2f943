// kinsynth identify-axes MODEL --data FILE: closed-form identification of
// every joint axis from measurements that move one joint at a time (paper
// 5.2), and the first-approximation model (eq. 17) built from them.
#include <iostream>
#include <memory>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/data_options.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_file.hpp"
#include "error/error.hpp"
#include "estimation/axis_experiment.hpp"
#include "io/measurement_file.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"
#include "report/axes_json.hpp"

namespace kinsynth::cli {
namespace {

struct AxesOptions {
  ModelArgument model;
  DataFormatArguments format;
  std::string data, out;
  bool force = false, json = false;
};

// --out: the first-approximation model; the note goes to stderr with
// --json, whose stdout is the document alone.
void write_model(const AxesOptions& o, const AxisExperiment& e) {
  if (o.out.empty()) return;
  write_output_file(o.out, print_model(e.model), o.force);
  (o.json ? std::cerr : std::cout) << "wrote the first-approximation model to " << o.out << "\n";
}

void run(const AxesOptions& o) {
  const Model model = load_model_argument(o.model);
  if (model.dof() == 0)
    throw CommandError(o.model.path + ": the model has no joints; identify-axes identifies the axes of its joints");
  const MeasurementTable table = load_measurements(model, o.data, measurement_format(o.format));
  AxisExperiment e;
  try {
    e = identify_axes(model, table.observations);
  } catch (const InputError& err) {
    throw CommandError(o.data + ": " + err.what());
  }
  if (o.json) {
    std::cout << axes_json(o.data, model, e) << "\n";
    write_model(o, e);
    return;
  }
  if (!e.rest.isZero(0.0))
    std::cout << "rest configuration (each joint's value in the measurements that do not move it): "
              << format_joint_values(model, e.rest)
              << "\nthe model's joint values are the readings: its zero is the joints' zero, not the rest\n";
  std::cout << "axes in the measuring frame (point on the axis, direction), fit residual:\n";
  for (std::size_t j = 0; j < e.axes.size(); ++j) {
    const IdentifiedAxis& a = e.axes[j];
    const Eigen::Vector3d p = a.frame.translation(), d = a.frame.linear().col(2);
    std::cout << fmt::format("  {:<4} ({:9.5f}, {:9.5f}, {:9.5f}) m  ({:8.5f}, {:8.5f}, {:8.5f})  rms {:.3g} mm", model.joints[j].variable,
                             p.x(), p.y(), p.z(), d.x(), d.y(), d.z(), a.rms_residual * 1e3);
    if (model.joints[j].type == JointType::Revolute) std::cout << fmt::format("  radius {:.5f} m", a.radius);
    std::cout << "\n";
  }
  if (e.axes.size() > 1) {
    std::cout << "angles between consecutive axes:\n";
    for (std::size_t j = 1; j < e.axes.size(); ++j) {
      const double c = e.axes[j - 1].frame.linear().col(2).dot(e.axes[j].frame.linear().col(2));
      std::cout << fmt::format("  {}-{}: {:.4f} deg\n", model.joints[j - 1].variable, model.joints[j].variable,
                               std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi);
    }
  }
  std::cout << "\nfirst-approximation model (eq. 17):\n" << format_chain(e.model) << "\n";
  write_model(o, e);
}

void bind_options(CommandBuilder& cmd, AxesOptions& o) {
  cmd.bind({{"--data", &o.data}, {"--out", &o.out}, {"--force", &o.force}, {"--json", &o.json}});
  bind_model_argument(cmd, o.model);
  bind_data_format_options(cmd, o.format);
}

}  // namespace

void register_identify_axes(CLI::App& app) { add_command(app, "identify-axes", bind_options, run); }

}  // namespace kinsynth::cli
