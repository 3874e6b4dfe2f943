#include "codegen/generate_code.hpp"

#include <map>

#include "codegen/codegen_error.hpp"
#include "codegen/cpp_printer.hpp"
#include "codegen/cpp_text.hpp"
#include "codegen/embedded_templates.hpp"
#include "codegen/kinematics_code.hpp"
#include "codegen/template_engine.hpp"

#ifndef KINSYNTH_VERSION
#error "KINSYNTH_VERSION must be defined by the build"
#endif

namespace kinsynth {
namespace {

template <class Range, class Format>
std::string braced_list(const Range& range, Format format) {
  std::string text = "{";
  bool first = true;
  for (const auto& item : range) {
    text += (first ? "" : ", ") + format(item);
    first = false;
  }
  return text + "}";
}


// The chain in the paper's notation, for the header's comment.
std::string chain_text(const Model& model) {
  std::string text;
  for (const Factor& f : model.factors) {
    if (!text.empty()) text += " ";
    switch (f.kind) {
      case Factor::Kind::Joint:
        text += elementary_name(f.motion) + "(" + model.joints[f.index].variable + ")";
        break;
      case Factor::Kind::Parameter:
        text += model.parameters[f.index].name + (model.parameters[f.index].fixed ? "(fixed)" : "");
        break;
      case Factor::Kind::Constant:
        text += elementary_name(f.motion) + "(" + shortest_decimal(f.value) + ")";
        break;
    }
  }
  return text.empty() ? "identity" : cpp_comment_text(text);
}

std::string preamble(const Model& model, Measurement measurement, const CodegenOptions& options) {
  std::string text = std::string(generated_marker) + " " + KINSYNTH_VERSION + " from the model '" + cpp_comment_text(model.name) +
                     "' (" + (measurement == Measurement::Pose ? "pose" : "position") + " measurements).\n";
  if (!options.command.empty()) text += "// Command: " + cpp_comment_text(options.command) + "\n";
  text += "// DO NOT EDIT: regenerate it from the model instead.";
  return text;
}

}  // namespace

std::vector<GeneratedFile> generate_code(const Model& model, Measurement measurement, const CodegenOptions& options) {
  if (const auto problem = cpp_identifier_problem(options.name))
    throw CodegenError("the generated code's name must be a C++ identifier (letters, digits, '_'), got '" +
                       cpp_comment_text(options.name) + "': " + *problem);
  const KinematicsCode code(model, measurement);
  const EmittedCode fk = code.forward_kinematics();
  const EmittedCode jj = code.joint_jacobian();
  const KinematicsCode::MeasureCode measure = code.measure();

  std::vector<std::size_t> free = code.free_parameters();
  std::map<std::string, std::string> values;
  values["preamble"] = preamble(model, measurement, options);
  values["name"] = options.name;
  values["model_name"] = cpp_comment_text(model.name.empty() ? options.name : model.name);
  values["measurement_name"] = measurement == Measurement::Pose ? "pose" : "position";
  values["measurement_layout"] =
      measurement == Measurement::Pose ? "tool point, then rotation vector of the end frame" : "tool point";
  values["chain"] = chain_text(model);
  values["dof"] = std::to_string(model.dof());
  values["parameter_count"] = std::to_string(free.size());
  values["measurement_size"] = std::to_string(measurement_rows(measurement));
  values["joint_names"] = braced_list(model.joints, [](const Joint& j) { return cpp_string_literal(j.variable); });
  values["joint_is_revolute"] =
      braced_list(model.joints, [](const Joint& j) -> std::string { return j.type == JointType::Revolute ? "true" : "false"; });
  values["joint_lower"] = braced_list(model.joints, [](const Joint& j) { return shortest_decimal(j.lower); });
  values["joint_upper"] = braced_list(model.joints, [](const Joint& j) { return shortest_decimal(j.upper); });
  values["parameter_names"] = braced_list(free, [&](std::size_t i) { return cpp_string_literal(model.parameters[i].name); });
  values["nominal_parameters"] =
      braced_list(free, [&](std::size_t i) { return shortest_decimal(model.parameters[i].nominal); });
  values["forward_kinematics_cost"] = fk.count.describe();
  values["forward_kinematics_body"] = fk.text;
  values["joint_jacobian_cost"] = jj.count.describe();
  values["joint_jacobian_body"] = jj.text;
  const EmittedCode both = code.pose_and_joint_jacobian();
  values["pose_and_joint_jacobian_cost"] = both.count.describe();
  values["pose_and_joint_jacobian_body"] = both.text;
  values["measure_cost"] = measure.count.describe();
  values["measure_g_only_cost"] = measure.g_only_count.describe();
  values["measure_body"] = measure.text;
  const EmittedCode fk_batch = code.forward_kinematics_batch();
  const EmittedCode jj_batch = code.joint_jacobian_batch();
  const EmittedCode measure_batch = code.measure_batch();
  const EmittedCode both_batch = code.pose_and_joint_jacobian_batch();
  values["pose_and_joint_jacobian_batch_cost"] = both_batch.count.describe();
  values["pose_and_joint_jacobian_batch_body"] = both_batch.text;
  values["forward_kinematics_batch_cost"] = fk_batch.count.describe();
  values["forward_kinematics_batch_body"] = fk_batch.text;
  values["joint_jacobian_batch_cost"] = jj_batch.count.describe();
  values["joint_jacobian_batch_body"] = jj_batch.text;
  values["measure_batch_cost"] = measure_batch.count.describe();
  values["measure_batch_body"] = measure_batch.text;

  const std::string template_name = "model_header.hpp.in";
  return {{options.name + ".hpp", render_template(template_name, template_text(template_name), values)}};
}

}  // namespace kinsynth
