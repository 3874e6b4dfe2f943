// kinsynth generate MODEL --measure position|pose --name NAME --out DIR:
// writes the model's straight-line C++ header (docs/codegen.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "codegen/generate_code.hpp"

namespace kinsynth::cli {
namespace {

struct GenerateOptions {
  std::string model;
  std::string measure;
  std::string name;
  std::string out;
  bool force = false;
};

bool starts_with_marker(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first_line;
  std::getline(in, first_line);
  return first_line.rfind(generated_marker, 0) == 0;
}

void write_file(const std::filesystem::path& path, const std::string& contents, bool force) {
  if (std::filesystem::exists(path) && !force && !starts_with_marker(path))
    throw CommandError("refusing to overwrite '" + path.string() +
                       "': it was not written by kinsynth (no generated-file preamble); use --force to replace it");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  out.close();
  if (!out) throw CommandError("cannot write '" + path.string() + "'");
}

}  // namespace

void register_generate(CLI::App& app) {
  auto opt = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Write specialised, allocation-free C++ for a model");
  cmd->add_option("MODEL", opt->model, "model file (.kin) or built-in robot name")->required();
  cmd->add_option("--measure", opt->measure, "what is measured: position (tool point) or pose")
      ->required()
      ->check(CLI::IsMember({"position", "pose"}));
  cmd->add_option("--name", opt->name,
                  "namespace kinsynth::generated::NAME and file NAME.hpp (default: the model's robot name)");
  cmd->add_option("--out", opt->out, "output directory (created if missing)")->required();
  cmd->add_flag("--force", opt->force, "overwrite files even if kinsynth did not write them");
  cmd->callback([opt] {
    const Model model = load_model_argument(opt->model);
    const Measurement measurement = opt->measure == "pose" ? Measurement::Pose : Measurement::Position;
    CodegenOptions options;
    options.name = opt->name.empty() ? model.name : opt->name;
    // The model's file name only, so the preamble does not depend on the
    // directory the command ran in.
    options.command = "kinsynth generate " + std::filesystem::path(opt->model).filename().string() +
                      " --measure " + opt->measure + " --name " + options.name;
    const std::vector<GeneratedFile> files = generate_code(model, measurement, options);
    const std::filesystem::path dir(opt->out);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) throw CommandError("cannot create directory '" + dir.string() + "': " + error.message());
    for (const GeneratedFile& f : files) {
      write_file(dir / f.name, f.contents, opt->force);
      std::cout << "wrote " << (dir / f.name).string() << "\n";
    }
  });
}

}  // namespace kinsynth::cli
