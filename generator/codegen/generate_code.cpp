#include "codegen/generate_code.hpp"

#include <map>

#include "codegen/braced_list.hpp"
#include "codegen/choose_evaluation.hpp"
#include "codegen/codegen_error.hpp"
#include "codegen/cpp_printer.hpp"
#include "codegen/cpp_text.hpp"
#include "codegen/embedded_templates.hpp"
#include "codegen/frame_chain_code.hpp"
#include "codegen/kinematics_code.hpp"
#include "codegen/template_engine.hpp"
#include "model/notation.hpp"

#ifndef KINSYNTH_VERSION
#error "KINSYNTH_VERSION must be defined by the build"
#endif

namespace kinsynth {
namespace {

// The chain factor by factor with the parameters' names, as the header's
// arrays name them, for the header's comment.
std::string chain_text(const Model& model) {
  std::string text;
  for (const Factor& f : model.factors) text += (text.empty() ? "" : " ") + factor_label(model, f);
  return text.empty() ? "identity" : cpp_comment_text(text);
}

// "pose", "position", "relative-pose" or "relative-position", as the
// command line names the rig.
std::string measurement_name(Measurement measurement, const CodegenOptions& options) {
  return std::string(options.measuring_frame ? "relative-" : "") + (measurement == Measurement::Pose ? "pose" : "position");
}

// What T and the outputs are: in the robot's base frame, or in the
// measuring instrument's when the chain starts with its frame.
std::string frame_note(const CodegenOptions& options) {
  if (!options.measuring_frame)
    return "// T is the flange (end frame, flange_pose); the tool point (tool_point in\n"
           "// that frame) is what forward_kinematics and the measurements give.";
  return "// mTx .. mRz, the last six parameters, place the robot's base in the\n"
         "// measuring instrument's frame (nominally the identity: start them from\n"
         "// runtime::register_measuring_frame). T is the flange (end frame,\n"
         "// flange_pose) in the instrument's frame, and so are the tool point\n"
         "// (tool_point in the end frame) that forward_kinematics and the\n"
         "// measurements give, and the Jacobians' rows (\"base frame\" below).";
}

std::string preamble(const Model& model, Measurement measurement, const CodegenOptions& options) {
  std::string text = std::string(generated_marker) + " " + KINSYNTH_VERSION + " from the model '" + cpp_comment_text(model.name) +
                     "' (" + measurement_name(measurement, options) + " measurements).\n";
  if (!options.command.empty()) text += "// Command: " + cpp_comment_text(options.command) + "\n";
  text += "// DO NOT EDIT: regenerate it from the model instead.";
  return text;
}

std::string cost_value(const OperationCount& c) {
  return "{" + std::to_string(c.trig_calls) + ", " + std::to_string(c.multiplications) + ", " +
         std::to_string(c.additions) + "}";
}

// The header's constant tables.
std::string constants(const Model& model, const KinematicsCode& code) {
  const std::vector<std::size_t>& free = code.free_parameters();
  std::vector<std::string> joint_names, revolute, lower, upper, parameter_names, values, tool, nonzero;
  for (const Joint& j : model.joints) {
    joint_names.push_back(cpp_string_literal(j.variable));
    revolute.push_back(j.type == JointType::Revolute ? "true" : "false");
    lower.push_back(shortest_decimal(j.lower));
    upper.push_back(shortest_decimal(j.upper));
  }
  for (std::size_t i : free) {
    parameter_names.push_back(cpp_string_literal(model.parameters[i].name));
    values.push_back(shortest_decimal(model.parameters[i].nominal));
  }
  const Eigen::Vector3d tool_point = model.tool_point_or_origin();
  for (int i = 0; i < 3; ++i) tool.push_back(shortest_decimal(tool_point[i]));
  for (bool entry : code.identification_nonzero()) nonzero.push_back(entry ? "true" : "false");
  return braced_declaration("inline constexpr std::array<std::string_view, dof> joint_names = ", joint_names) +
         braced_declaration("inline constexpr std::array<bool, dof> joint_is_revolute = ", revolute) +
         braced_declaration("inline constexpr std::array<double, dof> joint_lower = ", lower) +
         braced_declaration("inline constexpr std::array<double, dof> joint_upper = ", upper) +
         braced_declaration("inline constexpr std::array<std::string_view, parameter_count> parameter_names = ",
                            parameter_names) +
         "// The parameters' values in the model this header was generated from: the\n"
         "// nominal ones as written, or the calibrated ones when that model came\n"
         "// from `kinsynth identify --out`. Pass them, or values of your own, as params.\n" +
         braced_declaration("inline constexpr std::array<double, parameter_count> model_parameters = ", values) +
         "// The tool point in the end frame (the flange), metres: forward_kinematics'\n"
         "// position is flange_pose's position + rotation * tool_point.\n" +
         braced_declaration("inline constexpr std::array<double, 3> tool_point = ", tool) +
         "// Per entry of J_g_params (row-major): false where it is zero at every pose\n"
         "// and parameter vector (a base translation has no component along the\n"
         "// other axes), so that a sum of J^T J can skip its products.\n" +
         braced_declaration(
             "inline constexpr std::array<bool, (measurement_size * parameter_count)> identification_jacobian_nonzero = ",
             nonzero);
}

}  // namespace

std::vector<GeneratedFile> generate_code(const Model& model, Measurement measurement, const CodegenOptions& options) {
  if (const auto problem = cpp_identifier_problem(options.name))
    throw CodegenError("the generated code's name must be a C++ identifier (letters, digits, '_'), got '" +
                       cpp_comment_text(options.name) + "': " + *problem);
  const KinematicsCode code(model, measurement);
  const FrameChainCode frames(model, measurement, code.prepared_names());
  const std::vector<std::size_t> free = code.free_parameters();
  std::map<std::string, std::string> values;
  values["preamble"] = preamble(model, measurement, options);
  values["name"] = options.name;
  values["model_name"] = cpp_comment_text(model.name.empty() ? options.name : model.name);
  values["measurement_name"] = measurement_name(measurement, options);
  values["frame_note"] = frame_note(options);
  values["measurement_layout"] =
      measurement == Measurement::Pose ? "tool point, then rotation vector of the end frame" : "tool point";
  // The template's comment line is "//   T = {{chain}}".
  std::string chain = wrapped_comment("   T = " + chain_text(model), "       ");
  values["chain"] = chain.substr(9, chain.size() - 10);
  values["dof"] = std::to_string(model.dof());
  values["parameter_count"] = std::to_string(free.size());
  values["measurement_size"] = std::to_string(measurement_rows(measurement));
  values["constants"] = constants(model, code);
  values["constants"].pop_back();
  // The single-pose evaluation, in the form that is faster for this model;
  // forward_kinematics, flange_pose and measure without its Jacobian share
  // one evaluation (support::pose_outputs in the template).
  const unsigned pose_outputs = pose_output | flange_output | measurement_output;
  const unsigned single_pose_masks[] = {pose_outputs, pose_output | joint_jacobian_output,
                                        measurement_output | identification_output};
  std::vector<OperationCount> element_costs, frame_costs;
  for (unsigned mask : single_pose_masks) {
    element_costs.push_back(code.cost(mask));
    frame_costs.push_back(frames.cost(mask));
  }
  const bool by_frame = choose_single_pose_form(element_costs, frame_costs) == SinglePoseForm::FrameByFrame;
  const std::vector<OperationCount>& single_pose_costs = by_frame ? frame_costs : element_costs;

  values["prepared_members"] = code.prepared_members() + (by_frame ? frames.prepared_members() : "");
  if (values["prepared_members"].empty())
    values["prepared_members"] = "  // Nothing: the evaluations read no parameter.\n";
  EmittedCode prepare = code.prepare();
  if (by_frame) {
    const EmittedCode frames_prepare = frames.prepare();
    prepare.text += frames_prepare.text;
    prepare.count += frames_prepare.count;
  }
  if (!mentions(prepare.text, "params[")) prepare.text = "  (void)params;\n" + prepare.text;
  if (!mentions(prepare.text, "sincos(")) prepare.text = "  (void)sincos;\n" + prepare.text;
  values["prepare_body"] = prepare.text;
  values["evaluate_form"] = by_frame ? "frame by frame (support_frame.hpp)" : "element by element";
  values["evaluate_body"] = by_frame ? frames.evaluate() : code.evaluate();
  values["evaluate_batch_body"] = code.evaluate_batch();

  const struct {
    const char* name;
    OperationCount count;
  } costs[] = {
      {"prepare_cost", prepare.count},
      {"forward_kinematics_cost", single_pose_costs[0]},
      {"flange_pose_cost", single_pose_costs[0]},
      {"pose_and_joint_jacobian_cost", single_pose_costs[1]},
      {"measure_cost", single_pose_costs[2]},
      {"forward_kinematics_batch_cost", code.batch_cost(pose_outputs)},
      {"flange_pose_batch_cost", code.batch_cost(pose_outputs)},
      {"pose_and_joint_jacobian_batch_cost", code.batch_cost(pose_output | joint_jacobian_output)},
      {"measure_batch_cost", code.batch_cost(measurement_output | identification_output)},
  };
  for (const auto& [name, count] : costs) values[std::string(name) + "_value"] = cost_value(count);

  const std::string template_name = "model_header.hpp.in";
  return {{options.name + ".hpp", render_template(template_name, template_text(template_name), values)}};
}

}  // namespace kinsynth
