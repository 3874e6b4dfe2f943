// kinsynth fk MODEL --q ...: forward kinematics at a configuration.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/quantity_list.hpp"
#include "report/describe.hpp"
#include "report/fk_json.hpp"
#include "kinematics/forward.hpp"

namespace kinsynth::cli {
namespace {

struct FkOptions {
  ModelArgument model;
  std::string q;
  std::vector<std::string> set;
  std::string tool_point;
  bool json = false;
};

// "--set Tx1=0.44" overrides a parameter's value for this evaluation.
void apply_overrides(const Model& model, const std::vector<std::string>& overrides, Eigen::VectorXd& params) {
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos) throw CommandError("--set: expected NAME=VALUE, got '" + o + "'");
    const std::string name = o.substr(0, eq);
    const auto index = model.find_parameter(name);
    if (!index) throw CommandError("--set: unknown parameter '" + name + "'");
    const auto values = parse_quantity_list(o.substr(eq + 1), "--set " + name);
    if (values.size() != 1) throw CommandError("--set " + name + ": one value expected");
    const Motion dim = model.parameters[*index].motion.motion;
    if (values[0].dimension && *values[0].dimension != dim)
      throw CommandError("--set " + name + ": wrong unit for this parameter");
    params[static_cast<Eigen::Index>(*index)] = values[0].value * values[0].to_si;
  }
}

void bind_options(CommandBuilder& cmd, FkOptions& o) {
  cmd.bind({{"--q", &o.q}, {"--set", &o.set}, {"--tool-point", &o.tool_point}, {"--json", &o.json}});
  bind_model_argument(cmd, o.model);
}

void run(const FkOptions& o) {
  Model model = load_model_argument(o.model);
  if (!o.tool_point.empty()) model.tool_point = parse_point(o.tool_point, "--tool-point");
  const Eigen::VectorXd q = parse_joint_values(model, o.q);
  Eigen::VectorXd params = model.nominal_parameters();
  apply_overrides(model, o.set, params);
  const Eigen::Isometry3d end = forward_kinematics(model, q, params);
  if (o.json) {
    std::cout << fk_json(model, q, end) << "\n";
    return;
  }
  std::cout << "end frame of " << (model.name.empty() ? "the model" : model.name) << ":\n"
            << describe_pose(end);
  if (model.tool_point) {
    const Eigen::Vector3d t = end * *model.tool_point;
    std::cout << "tool point: x = " << t.x() << " m, y = " << t.y() << " m, z = " << t.z() << " m\n";
  }
}

}  // namespace

void register_fk(CLI::App& app) { add_command(app, "fk", bind_options, run); }

}  // namespace kinsynth::cli
