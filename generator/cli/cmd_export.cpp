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
#include "cli/output_options.hpp"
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

}  // namespace

void register_export(CLI::App& app) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a model (typically a calibrated one) as URDF, a standard or modified DH table, per-joint transforms in "
      "YAML, or a model file");
  add_model_argument(*cmd, opt->model);
  cmd->add_option("--format", opt->format,
                  "urdf: the original URDF (--urdf) with the chain's joint origins carrying the model, or a fresh "
                  "chain; dh / mdh: a standard / modified (Craig, with Hayati's beta for nearly parallel axes) "
                  "Denavit-Hartenberg table in the model language; yaml: per-joint origins, axes and offsets; kin: "
                  "the model language")
      ->required()
      ->check(CLI::IsMember({"urdf", "dh", "mdh", "yaml", "kin"}));
  cmd->add_option("--out", opt->out, "file to write")->required();
  cmd->add_option("--urdf", opt->original,
                  "the robot's original URDF, which is copied with only the joint origins of the chain --base..--tip "
                  "changed (never modified itself)");
  add_force_flag(*cmd, opt->force, "an existing output file");
  cmd->callback([opt] {
    // --base/--tip select the chain of the URDF: MODEL's when it is one, else the original's.
    ModelArgument source = opt->model;
    if (!is_urdf_path(source.path)) source.base = source.tip = "";
    const Model model = load_model_argument(source);
    std::string text;
    if (opt->format == "urdf") {
      text = urdf_text(*opt, model);
    } else {
      if (!opt->original.empty()) throw CommandError("--urdf is used with --format urdf only");
      if (opt->format == "yaml")
        text = joint_table_yaml(model);
      else if (opt->format == "dh")
        text = standard_dh_text(model);
      else if (opt->format == "mdh")
        text = modified_dh_text(model);
      else
        text = print_model(model);
    }
    write_output_file(opt->out, text, opt->force);
    std::cout << "wrote " << opt->out << " (" << opt->format << ", " << model.dof() << " joints)\n";
  });
}

}  // namespace kinsynth::cli
