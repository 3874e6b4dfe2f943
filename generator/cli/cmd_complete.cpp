// kinsynth complete MODEL: the paper's complete redundant model (eq. 5) of a
// nominal model, as a model file.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "analysis/complete_model.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "report/describe.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"

namespace kinsynth::cli {

void register_complete(CLI::App& app) {
  auto model_path = std::make_shared<ModelArgument>();
  CLI::App* cmd = app.add_subcommand(
      "complete",
      "Print the complete redundant model (paper eq. 5): a block [Tx Ty Tz Rx Ry Rz] at the base and after every "
      "joint plus a joint offset per joint, carrying the nominal geometry; the output is a model file");
  add_model_argument(*cmd, *model_path);
  cmd->callback([model_path] {
    const Model nominal = load_model_argument(*model_path);
    const Model complete = complete_model(nominal);
    std::cout << "# complete model of T = " << format_chain(nominal) << "\n"
              << "# T = " << format_chain(complete) << "\n"
              << print_model(complete) << describe_model(complete);
  });
}

}  // namespace kinsynth::cli
