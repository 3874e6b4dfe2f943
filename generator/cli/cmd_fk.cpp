// kinsynth fk MODEL --q ...: forward kinematics at a configuration.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_options.hpp"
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

}  // namespace

void register_fk(CLI::App& app) {
  auto opt = std::make_shared<FkOptions>();
  CLI::App* cmd = app.add_subcommand("fk", "Forward kinematics: the end pose at given joint values");
  add_model_argument(*cmd, opt->model);
  cmd->add_option("--q", opt->q,
                  "joint values, comma- or blank-separated; radians and metres unless a unit is given "
                  "(e.g. \"0, 30deg, -45deg, 0, 10deg, 0\")")
      ->required();
  cmd->add_option("--set", opt->set, "override a parameter value, NAME=VALUE (repeatable)");
  add_json_flag(*cmd, opt->json);
  cmd->callback([opt] {
    const Model model = load_model_argument(opt->model);
    const Eigen::VectorXd q = parse_joint_values(model, opt->q);
    Eigen::VectorXd params = model.nominal_parameters();
    apply_overrides(model, opt->set, params);
    const Eigen::Isometry3d end = forward_kinematics(model, q, params);
    if (opt->json) {
      std::cout << fk_json(model, q, end) << "\n";
      return;
    }
    std::cout << "end frame of " << (model.name.empty() ? "the model" : model.name) << ":\n"
              << describe_pose(end);
    if (model.tool_point) {
      const Eigen::Vector3d t = end * *model.tool_point;
      std::cout << "tool point: x = " << t.x() << " m, y = " << t.y() << " m, z = " << t.z() << " m\n";
    }
  });
}

}  // namespace kinsynth::cli
