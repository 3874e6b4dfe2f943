// kinsynth show MODEL: the model in the paper's notation, as a model file.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "report/describe.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"

namespace kinsynth::cli {

void register_show(CLI::App& app) {
  auto model_path = std::make_shared<ModelArgument>();
  CLI::App* cmd = app.add_subcommand(
      "show", "Print a model in the paper's notation with its joints and parameters by role; the output is a model file");
  add_model_argument(*cmd, *model_path);
  cmd->callback([model_path] {
    const Model model = load_model_argument(*model_path);
    std::cout << "# T = " << format_chain(model) << "\n" << print_model(model) << describe_model(model);
  });
}

}  // namespace kinsynth::cli
