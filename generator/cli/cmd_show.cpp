// kinsynth show MODEL and kinsynth complete MODEL: a model in the paper's
// notation as a model file, as read or as its complete redundant model
// (paper eq. 5).
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "analysis/complete_model.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_file.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"
#include "report/describe.hpp"

namespace kinsynth::cli {
namespace {

struct ShowArguments {
  ModelArgument model;
  std::string out;
  bool force = false;
};

void bind_options(CommandBuilder& cmd, ShowArguments& o) {
  cmd.bind({{"--out", &o.out}, {"--force", &o.force}});
  bind_model_argument(cmd, o.model);
}

void show(const ShowArguments& o) {
  const Model model = load_model_argument(o.model);
  std::ostringstream text;
  text << "# T = " << format_chain(model) << "\n" << print_model(model) << describe_model(model);
  write_output_or_print(o.out, text.str(), o.force, "the model");
}

void complete(const ShowArguments& o) {
  const Model nominal = load_model_argument(o.model);
  const Model complete = complete_model(nominal);
  std::ostringstream text;
  text << "# complete model of T = " << format_chain(nominal) << "\n"
       << "# T = " << format_chain(complete) << "\n"
       << print_model(complete) << describe_model(complete);
  write_output_or_print(o.out, text.str(), o.force, "the complete model");
}

}  // namespace

void register_show(CLI::App& app) { add_command(app, "show", bind_options, show); }

void register_complete(CLI::App& app) { add_command(app, "complete", bind_options, complete); }

}  // namespace kinsynth::cli
