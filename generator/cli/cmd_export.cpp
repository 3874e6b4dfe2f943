// kinsynth export MODEL --format urdf|dh|mdh|yaml|kin --out FILE [--urdf ORIGINAL]:
// a (calibrated) model in the formats controllers and ROS read.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_file.hpp"
#include "io/printer.hpp"
#include "io/dh_export.hpp"
#include "io/joint_table.hpp"
#include "io/urdf_export.hpp"

namespace kinsynth::cli {
namespace {

struct ExportOptions {
  ModelArgument model;
  std::string format;
  std::string out;
  std::string original;
  bool force = false;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CommandError("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string urdf_text(const ExportOptions& o, const Model& model) {
  std::string original = o.original;
  if (original.empty() && is_urdf_path(o.model.path)) original = o.model.path;
  if (original.empty()) return model_urdf(model);
  if (!std::filesystem::exists(original)) throw CommandError("--urdf: no file '" + original + "'");
  std::error_code ec;
  if (std::filesystem::exists(o.out) && std::filesystem::equivalent(o.out, original, ec))
    throw CommandError("--out '" + o.out + "' is the original URDF; the original is never overwritten, choose another file");
  const UrdfChain chain = read_urdf_chain(original, {o.model.base, o.model.tip});
  return calibrated_urdf(read_text(original), chain, model);
}

void bind_options(CommandBuilder& cmd, ExportOptions& o) {
  cmd.bind({{"--format", &o.format}, {"--out", &o.out}, {"--urdf", &o.original}, {"--force", &o.force}});
  bind_model_argument(cmd, o.model);
}

void run(const ExportOptions& o) {
  // --base/--tip select the chain of the URDF: MODEL's when it is one, else the original's.
  ModelArgument source = o.model;
  if (!is_urdf_path(source.path)) source.base = source.tip = "";
  const Model model = load_model_argument(source);
  std::string text;
  if (o.format == "urdf") {
    text = urdf_text(o, model);
  } else {
    if (!o.original.empty()) throw CommandError("--urdf is used with --format urdf only");
    if (o.format == "yaml")
      text = joint_table_yaml(model);
    else if (o.format == "dh")
      text = standard_dh_text(model);
    else if (o.format == "mdh")
      text = modified_dh_text(model);
    else
      text = print_model(model);
  }
  write_output_file(o.out, text, o.force);
  std::cout << "wrote " << o.out << " (" << o.format << ", " << model.dof() << " joints)\n";
}

}  // namespace

void register_export(CLI::App& app) { add_command(app, "export", bind_options, run); }

}  // namespace kinsynth::cli
