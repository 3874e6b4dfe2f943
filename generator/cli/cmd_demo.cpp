// kinsynth demo: the main job on the built-in PUMA-560.
#include <iostream>
#include <numbers>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/report.hpp"
#include "kinematics/forward.hpp"
#include "parse/printer.hpp"

namespace kinsynth::cli {

void register_demo(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("demo", "Run the main job on the built-in PUMA-560");
  cmd->callback([] {
    const Model model = load_model_argument("puma560");
    std::cout << "== PUMA-560 model (built in; `kinsynth show puma560` prints it as a file)\n"
              << "T = " << format_chain(model) << "\n\n"
              << describe_model(model) << "\n";
    constexpr double deg = std::numbers::pi / 180.0;
    Eigen::VectorXd q(6);
    q << 0, -45 * deg, 180 * deg, 0, 45 * deg, 0;
    std::cout << "== Forward kinematics at q = (0, -45, 180, 0, 45, 0) deg\n"
              << describe_pose(forward_kinematics(model, q, model.nominal_parameters()));
  });
}

}  // namespace kinsynth::cli
