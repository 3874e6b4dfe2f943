// kinsynth generate MODEL --measure position|pose --name NAME --out DIR:
// synthesises the model's complete, irreducible calibration model for the
// rig (or takes the model as written) and writes its straight-line C++
// header (docs/codegen.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_file.hpp"
#include "cli/rig_options.hpp"
#include "report/synthesis_report.hpp"
#include "codegen/cpp_text.hpp"
#include "codegen/generate_code.hpp"
#include "estimation/calibration.hpp"
#include "model/notation.hpp"

namespace kinsynth::cli {
namespace {

struct GenerateOptions {
  ModelArgument model;
  RigArguments rig;
  SynthesisArguments synthesis;
  std::string name;
  std::string out;
  bool as_written = false;
  bool force = false;
};

// The command as a user would retype it, for the preamble: the model's file
// name only, so the output does not depend on the directory it ran in.
std::string command_line(const GenerateOptions& o, const std::string& name) {
  std::string c = "kinsynth generate " + std::filesystem::path(o.model.path).filename().string() + " --measure " + o.rig.measure;
  if (o.as_written) c += " --as-written";
  if (!o.synthesis.method.empty()) c += " --method " + o.synthesis.method;
  if (!o.synthesis.strategy.empty()) c += " --strategy " + o.synthesis.strategy;
  if (!o.rig.tool_point.empty()) c += " --tool-point " + o.rig.tool_point;
  if (o.rig.samples != 0) c += " --samples " + std::to_string(o.rig.samples);
  if (o.rig.seed != 1) c += " --seed " + std::to_string(o.rig.seed);
  return c + " --name " + name;
}

void bind_options(CommandBuilder& cmd, GenerateOptions& o) {
  cmd.bind({{"--as-written", &o.as_written}, {"--name", &o.name}, {"--out", &o.out}, {"--force", &o.force}});
  bind_rig_options(cmd, o.rig);
  bind_model_argument(cmd, o.model);
  bind_synthesis_options(cmd, o.synthesis);
}

void run(const GenerateOptions& o) {
  const Model nominal = load_model_argument(o.model);
  const std::string name = o.name.empty() ? nominal.name : o.name;
  if (const auto problem = cpp_identifier_problem(name))
    throw CommandError(o.name.empty() ? "the robot name '" + cpp_comment_text(name) +
                                               "' cannot name the generated code (" + *problem + "); give --name"
                                         : "--name '" + cpp_comment_text(name) + "' is not usable as a C++ identifier: " +
                                               *problem);
  MeasurementSpec spec = measurement_spec(o.rig, nominal);
  Model model = nominal;
  if (spec.tool_point) model.tool_point = spec.tool_point;
  if (!o.as_written) {
    const SynthesisResult reduced = synthesize(nominal, spec, synthesis_options(o.synthesis, o.rig));
    model = reduced.reduced;
    if (!reduced.fallback_reason.empty())
      std::cout << "the rules method gave way to the columns method (strategy " << reduced.strategy_applied
                << "): " << reduced.fallback_reason << "\n";
    std::cout << "reduced model: " << format_chain(model) << "\nproof: " << proof_line(reduced.proof) << "\n";
  } else if (!o.synthesis.method.empty() || !o.synthesis.strategy.empty()) {
    throw CommandError("--method and --strategy choose how the model is synthesised; they do not go with --as-written");
  }
  // A relative rig measures M p: the code carries the measuring frame's
  // block in front of the robot, its six parameters (mTx .. mRz) last,
  // nominally the identity; start them from a registration of the nominal
  // tool points onto the measured ones (kinsynth identify prints one).
  if (is_relative(spec.kind)) model = with_measuring_frame(model, BlockValues{});
  CodegenOptions options;
  options.name = name;
  options.command = command_line(o, options.name);
  options.measuring_frame = is_relative(spec.kind);
  const std::vector<GeneratedFile> files = generate_code(model, observed_quantity(spec.kind), options);
  const std::filesystem::path dir(o.out);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw CommandError("cannot create directory '" + dir.string() + "': " + error.message());
  // What the code measures, said with the file: --measure defaults to pose,
  // and a model file does not record the rig it was synthesised for.
  const bool pose = observed_quantity(spec.kind) == Measurement::Pose;
  const std::string measured = std::string(" for ") + o.rig.measure + " measurements (" +
                               (pose ? "6 values per pose: the tool point and the rotation vector"
                                     : "3 values per pose: the tool point") +
                               "), " + std::to_string(model.free_parameters().size()) + " parameters";
  for (const GeneratedFile& f : files) {
    write_generated_file(dir / f.name, f.contents, o.force, generated_marker);
    std::cout << "wrote " << (dir / f.name).string() << measured << "\n";
  }
}

}  // namespace

void register_generate(CLI::App& app) { add_command(app, "generate", bind_options, run); }

}  // namespace kinsynth::cli
