// kinsynth show MODEL and kinsynth complete MODEL: a model in the paper's
// notation as a model file, as read or as its complete redundant model
// (paper eq. 5).
#include <iostream>

#include <CLI/CLI.hpp>

#include "analysis/complete_model.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"
#include "report/describe.hpp"

namespace kinsynth::cli {
namespace {

void show(const ModelArgument& argument) {
  const Model model = load_model_argument(argument);
  std::cout << "# T = " << format_chain(model) << "\n" << print_model(model) << describe_model(model);
}

void complete(const ModelArgument& argument) {
  const Model nominal = load_model_argument(argument);
  const Model complete = complete_model(nominal);
  std::cout << "# complete model of T = " << format_chain(nominal) << "\n"
            << "# T = " << format_chain(complete) << "\n"
            << print_model(complete) << describe_model(complete);
}

}  // namespace

void register_show(CLI::App& app) { add_command(app, "show", bind_model_argument, show); }

void register_complete(CLI::App& app) { add_command(app, "complete", bind_model_argument, complete); }

}  // namespace kinsynth::cli
