#include "codegen/kinematics_code.hpp"

#include <cctype>

namespace kinsynth {
namespace {

std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> input_text(const symbolic::SymbolicChain& chain,
                                                                const std::string& joint_array) {
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> text;
  for (std::size_t i = 0; i < chain.joints.size(); ++i)
    text[chain.joints[i]] = joint_array + "[" + std::to_string(i) + "]";
  int column = 0;
  for (const auto& p : chain.parameters)
    if (p) text[*p] = "params[" + std::to_string(column++) + "]";
  return text;
}

// Whether `code` indexes the array `name` (as `name[`, not as the end of a
// longer identifier such as J_pose_q[).
bool reads_array(const std::string& code, const std::string& name) {
  const std::string pattern = name + "[";
  for (std::size_t at = code.find(pattern); at != std::string::npos; at = code.find(pattern, at + 1)) {
    const char before = at == 0 ? ' ' : code[at - 1];
    if (!(std::isalnum(static_cast<unsigned char>(before)) || before == '_')) return true;
  }
  return false;
}

std::string row_major(const std::string& array, std::size_t row, std::size_t column, std::size_t columns) {
  return array + "[" + std::to_string(row * columns + column) + "]";
}

}  // namespace

KinematicsCode::KinematicsCode(const Model& model, Measurement measurement)
    : model_(model),
      measurement_(measurement),
      chain_(symbolic::build_symbolic_chain(model)),
      definitions_(chain_.definitions),
      free_(model.free_parameters()),
      printer_(input_text(chain_, "q")) {
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    std::vector<GiNaC::ex> lever(3);
    if (model.factors[k].kind != Factor::Kind::Constant && model.factors[k].motion.motion == Motion::Rotation)
      for (unsigned i = 0; i < 3; ++i)
        lever[i] = definitions_.bind("lever" + std::to_string(k + 1) + "_" + std::to_string(i),
                                     chain_.tool_position(i, 0) - chain_.frames[k](i, 3),
                                     "tool point relative to the frame after " + chain_.factor_labels[k]);
    lever_.push_back(lever);
  }
}

std::vector<GiNaC::ex> KinematicsCode::factor_column(std::size_t k) const {
  const Elementary e = model_.factors[k].motion;
  const unsigned a = static_cast<unsigned>(e.axis);
  const GiNaC::matrix& frame = chain_.frames[k];
  const GiNaC::ex w[3] = {frame(0, a), frame(1, a), frame(2, a)};
  std::vector<GiNaC::ex> column(6, 0);
  if (e.motion == Motion::Translation) {
    for (unsigned i = 0; i < 3; ++i) column[i] = w[i];
  } else {
    const auto& d = lever_[k];
    column[0] = w[1] * d[2] - w[2] * d[1];
    column[1] = w[2] * d[0] - w[0] * d[2];
    column[2] = w[0] * d[1] - w[1] * d[0];
    for (unsigned i = 0; i < 3; ++i) column[3 + i] = w[i];
  }
  return column;
}

std::vector<OutputBlock> KinematicsCode::pose_blocks(const std::string& rotation_array,
                                                     const std::string& position_array) const {
  OutputBlock rotation{rotation_array + " != nullptr", "end-frame rotation, row-major", {}, {}, {}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      rotation.assignments.push_back({row_major(rotation_array, i, j, 3), chain_.end_frame(i, j)});
  OutputBlock position{"", "tool point in the base frame", {}, {}, {}};
  for (unsigned i = 0; i < 3; ++i)
    position.assignments.push_back({position_array + "[" + std::to_string(i) + "]", chain_.tool_position(i, 0)});
  return {rotation, position};
}

std::vector<OutputBlock> KinematicsCode::measurement_blocks(const std::string& g_array) const {
  OutputBlock g{g_array + " != nullptr", "", {}, {}, {}};
  g.comment = measurement_ == Measurement::Pose ? "measurement: tool point, then rotation vector of the end frame"
                                                : "measurement: tool point";
  for (unsigned i = 0; i < 3; ++i)
    g.assignments.push_back({g_array + "[" + std::to_string(i) + "]", chain_.tool_position(i, 0)});
  if (measurement_ == Measurement::Pose) {
    g.lines_before.push_back("T end_rotation[9];");
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        g.assignments.push_back({row_major("end_rotation", i, j, 3), chain_.end_frame(i, j)});
    g.lines_after.push_back("detail::rotation_vector(end_rotation, " + g_array + " + 3);");
  }
  return {g};
}

std::vector<OutputBlock> KinematicsCode::identification_blocks(const std::string& J_array,
                                                               const std::string& condition) const {
  const std::size_t rows = static_cast<std::size_t>(measurement_rows(measurement_));
  std::vector<std::vector<GiNaC::ex>> J(rows, std::vector<GiNaC::ex>(free_.size(), 0));
  std::vector<int> column_of(model_.parameter_count(), -1);
  for (std::size_t c = 0; c < free_.size(); ++c) column_of[free_[c]] = static_cast<int>(c);
  for (std::size_t k = 0; k < model_.factors.size(); ++k) {
    const Factor& f = model_.factors[k];
    if (f.kind == Factor::Kind::Constant) continue;
    const std::size_t parameter = f.kind == Factor::Kind::Parameter ? f.index : model_.joints[f.index].offset;
    const int c = column_of[parameter];
    if (c < 0) continue;  // fixed: not identified
    const std::vector<GiNaC::ex> column = factor_column(k);
    for (std::size_t r = 0; r < rows; ++r) J[r][static_cast<std::size_t>(c)] += column[r];
  }
  OutputBlock block{condition, "identification Jacobian, " + std::to_string(rows) + " x " + std::to_string(free_.size()) +
                            ", row-major",
                    {}, {}, {}};
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < free_.size(); ++c)
      block.assignments.push_back({row_major(J_array, r, c, free_.size()), J[r][c]});
  return {block};
}

std::string KinematicsCode::finish(const std::string& body) const {
  std::string prologue = "  using std::cos;\n  using std::sin;\n";
  // A model without free parameters or joints leaves an argument unread.
  if (!reads_array(body, "params")) prologue += "  (void)params;\n";
  if (!reads_array(body, "q")) prologue += "  (void)q;\n";
  return prologue + body;
}

EmittedCode KinematicsCode::forward_kinematics() const {
  EmittedCode code = emit_straight_line(definitions_.definitions(), pose_blocks("rotation", "position"), printer_, "  ");
  code.text = finish(code.text);
  return code;
}

std::vector<OutputBlock> KinematicsCode::joint_jacobian_blocks(const std::string& J_array) const {
  std::vector<std::vector<GiNaC::ex>> J(6, std::vector<GiNaC::ex>(model_.dof(), 0));
  for (std::size_t k = 0; k < model_.factors.size(); ++k) {
    const Factor& f = model_.factors[k];
    if (f.kind != Factor::Kind::Joint) continue;
    const std::vector<GiNaC::ex> column = factor_column(k);
    for (std::size_t r = 0; r < 6; ++r) J[r][f.index] += column[r];
  }
  OutputBlock block{"", "joint Jacobian, 6 x " + std::to_string(model_.dof()) + ", row-major", {}, {}, {}};
  for (std::size_t r = 0; r < 6; ++r)
    for (std::size_t c = 0; c < model_.dof(); ++c)
      block.assignments.push_back({row_major(J_array, r, c, model_.dof()), J[r][c]});
  return {block};
}

EmittedCode KinematicsCode::joint_jacobian() const {
  EmittedCode code = emit_straight_line(definitions_.definitions(), joint_jacobian_blocks("J_pose_q"), printer_, "  ");
  code.text = finish(code.text);
  return code;
}

EmittedCode KinematicsCode::pose_and_joint_jacobian() const {
  std::vector<OutputBlock> blocks = pose_blocks("rotation", "position");
  for (OutputBlock& b : joint_jacobian_blocks("J_pose_q")) blocks.push_back(std::move(b));
  EmittedCode code = emit_straight_line(definitions_.definitions(), blocks, printer_, "  ");
  code.text = finish(code.text);
  return code;
}

KinematicsCode::MeasureCode KinematicsCode::measure() const {
  const EmittedCode g_only = emit_straight_line(definitions_.definitions(), measurement_blocks("g"), printer_, "    ");
  std::vector<OutputBlock> full = measurement_blocks("g");
  for (OutputBlock& b : identification_blocks("J_g_params", "")) full.push_back(std::move(b));
  const EmittedCode with_jacobian = emit_straight_line(definitions_.definitions(), full, printer_, "  ");
  std::string text = "  if (J_g_params == nullptr) {\n    if (g == nullptr) return;\n" + g_only.text +
                     "    return;\n  }\n" + with_jacobian.text;
  return {finish(text), with_jacobian.count, g_only.count};
}

EmittedCode KinematicsCode::batch(const std::vector<OutputBlock>& blocks,
                                  const std::vector<std::string>& pointer_lines) const {
  const std::vector<symbolic::Definition>& defs = definitions_.definitions();
  const std::vector<bool> needed = needed_definitions(defs, blocks);
  // Which definitions change from pose to pose: those that reach a joint.
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> varies;
  for (const GiNaC::symbol& q : chain_.joints) varies[q] = true;
  std::vector<bool> per_pose(defs.size(), false);
  for (std::size_t i = 0; i < defs.size(); ++i) {
    for (const GiNaC::symbol& s : symbolic::symbols_of(defs[i].value))
      if (varies.count(s)) per_pose[i] = true;
    if (per_pose[i]) varies[defs[i].symbol] = true;
  }
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> from_table;  // per-pose sin/cos -> its table
  std::vector<const symbolic::TrigDefinition*> pose_trig;
  const auto is_needed = [&](const GiNaC::symbol& s) {
    const int i = definitions_.index_of(s);
    return i >= 0 && needed[static_cast<std::size_t>(i)];
  };
  for (const symbolic::TrigDefinition& t : chain_.trig) {
    if (!varies.count(t.cosine) || !(is_needed(t.cosine) || is_needed(t.sine))) continue;
    pose_trig.push_back(&t);
    from_table[t.cosine] = "table_" + t.cosine.get_name();
    from_table[t.sine] = "table_" + t.sine.get_name();
  }

  EmittedCode out;
  std::vector<bool> once(defs.size()), each_pose(defs.size());
  for (std::size_t i = 0; i < defs.size(); ++i) {
    once[i] = needed[i] && !per_pose[i];
    each_pose[i] = needed[i] && per_pose[i] && !from_table.count(defs[i].symbol);
  }
  // Inside a block, joint j of pose k is joint_values_j[k].
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> block_inputs = input_text(chain_, "q");
  for (std::size_t j = 0; j < chain_.joints.size(); ++j)
    block_inputs[chain_.joints[j]] = "joint_values_" + std::to_string(j) + "[k]";
  const CppPrinter block_printer(block_inputs);

  // Every output that is not a number is computed into out_n[k] by a loop
  // over the whole block of 8 poses (fixed trip count, unit stride, no
  // branches: the compiler vectorises it across poses), then copied to the
  // caller's arrays in a second loop that handles nullptr outputs.
  std::vector<OutputBlock> copies = blocks;
  std::vector<std::pair<std::string, GiNaC::ex>> computed;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> computed_as;  // one array per distinct value
  for (OutputBlock& b : copies)
    for (Assignment& a : b.assignments) {
      if (GiNaC::is_a<GiNaC::numeric>(a.value)) continue;
      const auto known = computed_as.find(a.value);
      if (known != computed_as.end()) {
        a.value = known->second;
        continue;
      }
      const std::string name = "out_" + std::to_string(computed.size());
      computed.emplace_back(name, a.value);
      const GiNaC::ex element = GiNaC::symbol(name + "[k]");
      computed_as.emplace(a.value, element);
      a.value = element;
    }
  std::string compute_body;
  for (const symbolic::TrigDefinition* t : pose_trig)
    for (const GiNaC::symbol& s : {t->cosine, t->sine})
      if (is_needed(s)) compute_body += "      const T " + s.get_name() + " = " + from_table[s] + "[k];\n";
  compute_body += emit_definitions(defs, each_pose, block_printer, "      ", out.count);
  for (const auto& [name, value] : computed)
    compute_body += "      " + name + "[k] = " + block_printer.print(value, out.count) + ";\n";
  std::string trig_body;
  for (const symbolic::TrigDefinition* t : pose_trig) {
    OperationCount angle_count;
    trig_body += "      detail::sincos(" + block_printer.print(t->angle, angle_count) + ", " + from_table[t->sine] +
                 "[k], " + from_table[t->cosine] + "[k]);\n";
    out.count.additions += angle_count.additions;
    out.count.trig_calls += 2;  // polynomial, not library, sin and cos
  }
  std::string copy_body;
  for (const std::string& line : pointer_lines) copy_body += "      " + line + "\n";
  OperationCount copying;  // plain copies: nothing to count
  copy_body += emit_blocks(copies, block_printer, "      ", copying);

  // Arrays of 8, declared only when used.
  const auto declare = [](const std::vector<std::string>& names, const std::string& initialiser) {
    if (names.empty()) return std::string();
    std::string line = "    T";
    for (std::size_t i = 0; i < names.size(); ++i)
      line += std::string(i == 0 ? " " : ", ") + names[i] + "[block]" + initialiser;
    return line + ";\n";
  };
  std::vector<std::string> joint_arrays, tables, outputs;
  std::string gather;
  for (std::size_t j = 0; j < chain_.joints.size(); ++j) {
    const std::string name = "joint_values_" + std::to_string(j);
    if (!reads_array(trig_body + compute_body, name)) continue;
    joint_arrays.push_back(name);
    gather += "      " + name + "[k] = q[(start + k) * dof + " + std::to_string(j) + "];\n";
  }
  for (const symbolic::TrigDefinition* t : pose_trig) {
    tables.push_back(from_table[t->cosine]);
    tables.push_back(from_table[t->sine]);
  }
  for (const auto& c : computed) outputs.push_back(c.first);

  std::string text = "  static_assert(std::is_floating_point_v<T>, \"the batch entry points are for float and double\");\n";
  OperationCount once_per_call;  // not part of the per-pose cost
  const std::string once_text = emit_definitions(defs, once, printer_, "  ", once_per_call);
  if (!once_text.empty()) text += "  // Once per call: what depends only on the parameters.\n" + once_text;
  text += "  constexpr int block = 8;\n";
  text += "  for (int start = 0; start < count; start += block) {\n";
  text += "    const int poses = count - start < block ? count - start : block;\n";
  if (!gather.empty()) {
    text += "    // The block's joint values, zero past the last pose.\n";
    text += declare(joint_arrays, " = {}");
    text += "    for (int k = 0; k < poses; ++k) {\n" + gather + "    }\n";
  }
  if (!trig_body.empty()) {
    text += "    // Sines and cosines of the joint angles.\n";
    text += declare(tables, "");
    text += "    for (int k = 0; k < block; ++k) {\n" + trig_body + "    }\n";
  }
  if (!outputs.empty()) {
    text += "    // The outputs of all 8 poses.\n";
    text += declare(outputs, "");
    text += "    for (int k = 0; k < block; ++k) {\n" + compute_body + "    }\n";
  }
  text += "    for (int k = 0; k < poses; ++k) {\n" + copy_body + "    }\n  }\n";
  if (!reads_array(text, "q")) text += "  (void)q;\n";
  if (!reads_array(text, "params")) text += "  (void)params;\n";
  out.text = "  using std::cos;\n  using std::sin;\n" + text;
  return out;
}

EmittedCode KinematicsCode::forward_kinematics_batch() const {
  return batch(pose_blocks("rotation_pose", "position_pose"),
               {"T* const rotation_pose = rotation == nullptr ? nullptr : rotation + (start + k) * 9;",
                "T* const position_pose = position + (start + k) * 3;"});
}

EmittedCode KinematicsCode::joint_jacobian_batch() const {
  return batch(joint_jacobian_blocks("J_pose"), {"T* const J_pose = J_pose_q + (start + k) * 6 * dof;"});
}

EmittedCode KinematicsCode::pose_and_joint_jacobian_batch() const {
  std::vector<OutputBlock> blocks = pose_blocks("rotation_pose", "position_pose");
  for (OutputBlock& b : joint_jacobian_blocks("J_pose")) blocks.push_back(std::move(b));
  return batch(blocks, {"T* const rotation_pose = rotation == nullptr ? nullptr : rotation + (start + k) * 9;",
                        "T* const position_pose = position + (start + k) * 3;",
                        "T* const J_pose = J_pose_q + (start + k) * 6 * dof;"});
}

EmittedCode KinematicsCode::measure_batch() const {
  std::vector<OutputBlock> blocks = measurement_blocks("g_pose");
  for (OutputBlock& b : identification_blocks("J_pose", "J_pose != nullptr")) blocks.push_back(std::move(b));
  return batch(blocks, {"T* const g_pose = g == nullptr ? nullptr : g + (start + k) * measurement_size;",
                        "T* const J_pose = J_g_params == nullptr ? nullptr : J_g_params + (start + k) * "
                        "measurement_size * parameter_count;"});
}

}  // namespace kinsynth
