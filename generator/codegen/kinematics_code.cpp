#include "codegen/kinematics_code.hpp"

#include "codegen/braced_list.hpp"

#include <algorithm>
#include <map>

namespace kinsynth {
namespace {

using SymbolText = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

constexpr unsigned all_outputs =
    pose_output | joint_jacobian_output | measurement_output | identification_output | flange_output;

std::string row_major(const std::string& array, std::size_t row, std::size_t column, std::size_t columns) {
  return array + "[" + std::to_string(row * columns + column) + "]";
}

// "(Outputs & support::pose) != 0u" for the emitted `if constexpr`.
std::string mask_condition(unsigned mask) {
  const std::pair<unsigned, const char*> names[] = {{pose_output, "support::pose"},
                                                    {joint_jacobian_output, "support::joint_jacobian"},
                                                    {measurement_output, "support::measurement"},
                                                    {identification_output, "support::identification"},
                                                    {flange_output, "support::flange"}};
  std::string bits, others;
  int count = 0, other_count = 0;
  for (const auto& [bit, name] : names) {
    if (mask & bit) {
      bits += std::string(count++ == 0 ? "" : " | ") + name;
    } else {
      others += std::string(other_count++ == 0 ? "" : " | ") + name;
    }
  }
  // Most of the bits: written as all but the others, which keeps the line
  // within the column limit.
  if (count > 3 && other_count > 0)
    return "(Outputs & ~" + (other_count > 1 ? "(" + others + ")" : others) + ") != 0u";
  return "(Outputs & " + (count > 1 ? "(" + bits + ")" : bits) + ") != 0u";
}

// Names packed into `T a, b, c;` declarations of at most the column limit.
std::string declarations(const std::vector<std::string>& names, const std::string& indent,
                         const std::string& suffix) {
  std::string text, line;
  for (const std::string& name : names) {
    const std::string item = name + suffix;
    if (!line.empty() && line.size() + 2 + item.size() + 1 > emitted_column_limit) {
      text += line + ";\n";
      line.clear();
    }
    line += line.empty() ? indent + "T " + item : ", " + item;
  }
  if (!line.empty()) text += line + ";\n";
  return text;
}

}  // namespace

KinematicsCode::KinematicsCode(const Model& model, Measurement measurement)
    : model_(model),
      measurement_(measurement),
      chain_(symbolic::build_symbolic_chain(model)),
      definitions_(chain_.definitions),
      free_(model.free_parameters()),
      prepare_printer_({}),
      pose_printer_({}),
      block_printer_({}) {
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    std::vector<GiNaC::ex> lever(3);
    if (model.factors[k].kind != Factor::Kind::Constant && model.factors[k].motion.motion == Motion::Rotation)
      for (unsigned i = 0; i < 3; ++i)
        lever[i] = definitions_.bind("lever" + std::to_string(k + 1) + "_" + std::to_string(i),
                                     chain_.tool_position(i, 0) - chain_.frames[k](i, 3),
                                     "tool point relative to the frame after " + chain_.factor_labels[k]);
    lever_.push_back(lever);
  }

  // Which definitions change from pose to pose: those that reach a joint.
  const std::vector<symbolic::Definition>& defs = definitions_.definitions();
  for (const GiNaC::symbol& q : chain_.joints) varying_.insert(q);
  per_pose_.assign(defs.size(), false);
  for (std::size_t i = 0; i < defs.size(); ++i) {
    per_pose_[i] = varies(defs[i].value);
    if (per_pose_[i]) varying_.insert(defs[i].symbol);
  }

  // Prepared: the parameter-only definitions any output needs, with both
  // the sine and the cosine of an angle (they come from one sincos call).
  const std::vector<MaskedBlock> blocks = output_blocks();
  const std::vector<bool> needed = needed_definitions(defs, blocks_of(blocks, all_outputs));
  prepared_.assign(defs.size(), false);
  for (std::size_t i = 0; i < defs.size(); ++i) prepared_[i] = needed[i] && !per_pose_[i];
  for (const symbolic::TrigDefinition& t : chain_.trig) {
    const auto c = static_cast<std::size_t>(definitions_.index_of(t.cosine));
    const auto s = static_cast<std::size_t>(definitions_.index_of(t.sine));
    if (!per_pose_[c] && (prepared_[c] || prepared_[s])) prepared_[c] = prepared_[s] = true;
  }
  // The parameters that per-pose code or outputs read themselves.
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> read;
  const auto note = [&](const GiNaC::ex& e) {
    for (const GiNaC::symbol& s : symbolic::symbols_of(e)) read[s] = true;
  };
  for (std::size_t i = 0; i < defs.size(); ++i)
    if (needed[i] && per_pose_[i]) note(defs[i].value);
  for (const MaskedBlock& b : blocks)
    for (const Assignment& a : b.block.assignments) note(a.value);
  for (const auto& p : chain_.parameters)
    if (p && read.count(*p)) prepared_parameters_.push_back(*p);

  SymbolText prepare_text, pose_text;
  int column = 0;
  for (const auto& p : chain_.parameters)
    if (p) {
      prepare_text[*p] = "params[" + std::to_string(column++) + "]";
      pose_text[*p] = "prep." + p->get_name();
    }
  for (std::size_t i = 0; i < defs.size(); ++i)
    if (prepared_[i]) prepare_text[defs[i].symbol] = pose_text[defs[i].symbol] = "prep." + defs[i].symbol.get_name();
  SymbolText block_text = pose_text;
  for (std::size_t i = 0; i < chain_.joints.size(); ++i) {
    pose_text[chain_.joints[i]] = "q[" + std::to_string(i) + "]";
    block_text[chain_.joints[i]] = "joint_value_" + std::to_string(i);
  }
  prepare_printer_ = CppPrinter(prepare_text);
  pose_printer_ = CppPrinter(pose_text);
  block_printer_ = CppPrinter(block_text);
}

bool KinematicsCode::varies(const GiNaC::ex& value) const {
  for (const GiNaC::symbol& s : symbolic::symbols_of(value))
    if (varying_.count(s)) return true;
  return false;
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

std::vector<std::vector<GiNaC::ex>> KinematicsCode::identification_jacobian() const {
  const std::size_t rows = static_cast<std::size_t>(measurement_rows(measurement_));
  std::vector<std::vector<GiNaC::ex>> J_params(rows, std::vector<GiNaC::ex>(free_.size(), 0));
  std::vector<int> column_of(model_.parameter_count(), -1);
  for (std::size_t c = 0; c < free_.size(); ++c) column_of[free_[c]] = static_cast<int>(c);
  for (std::size_t k = 0; k < model_.factors.size(); ++k) {
    const Factor& f = model_.factors[k];
    if (f.kind == Factor::Kind::Constant) continue;
    const std::size_t parameter = f.kind == Factor::Kind::Parameter ? f.index : model_.joints[f.index].offset;
    const int c = column_of[parameter];
    if (c < 0) continue;  // fixed: not identified
    const std::vector<GiNaC::ex> column = factor_column(k);
    for (std::size_t r = 0; r < rows; ++r) J_params[r][static_cast<std::size_t>(c)] += column[r];
  }
  return J_params;
}

std::vector<bool> KinematicsCode::identification_nonzero() const {
  std::vector<bool> nonzero;
  for (const std::vector<GiNaC::ex>& row : identification_jacobian())
    for (const GiNaC::ex& entry : row) nonzero.push_back(!entry.is_zero());
  return nonzero;
}

std::vector<KinematicsCode::MaskedBlock> KinematicsCode::output_blocks() const {
  std::vector<MaskedBlock> out;
  const std::string rotation = "rotation", position = "position", J_q = "J_pose_q", g = "g", J_g = "J_g_params",
                    flange = "flange";

  OutputBlock rotation_block{rotation + " != nullptr", "end-frame rotation, row-major", {}, {}, {}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      rotation_block.assignments.push_back({row_major(rotation, i, j, 3), chain_.end_frame(i, j)});
  OutputBlock position_block{position + " != nullptr", "tool point in the base frame", {}, {}, {}};
  for (unsigned i = 0; i < 3; ++i)
    position_block.assignments.push_back({position + "[" + std::to_string(i) + "]", chain_.tool_position(i, 0)});
  // The rotation is the end frame's for the tool point and for the flange.
  out.push_back({pose_output | flange_output, rotation_block});
  out.push_back({pose_output, position_block});
  OutputBlock flange_block{flange + " != nullptr", "flange: origin of the end frame in the base frame", {}, {}, {}};
  for (unsigned i = 0; i < 3; ++i)
    flange_block.assignments.push_back({flange + "[" + std::to_string(i) + "]", chain_.end_frame(i, 3)});
  out.push_back({flange_output, flange_block});

  std::vector<std::vector<GiNaC::ex>> J(6, std::vector<GiNaC::ex>(model_.dof(), 0));
  for (std::size_t k = 0; k < model_.factors.size(); ++k) {
    const Factor& f = model_.factors[k];
    if (f.kind != Factor::Kind::Joint) continue;
    const std::vector<GiNaC::ex> column = factor_column(k);
    for (std::size_t r = 0; r < 6; ++r) J[r][f.index] += column[r];
  }
  OutputBlock joint_block{J_q + " != nullptr", "joint Jacobian, 6 x " + std::to_string(model_.dof()) + ", row-major",
                          {}, {}, {}};
  for (std::size_t r = 0; r < 6; ++r)
    for (std::size_t c = 0; c < model_.dof(); ++c)
      joint_block.assignments.push_back({row_major(J_q, r, c, model_.dof()), J[r][c]});
  out.push_back({joint_jacobian_output, joint_block});

  OutputBlock g_block{g + " != nullptr", "", {}, {}, {}};
  g_block.comment = measurement_ == Measurement::Pose ? "measurement: tool point, then rotation vector of the end frame"
                                                      : "measurement: tool point";
  for (unsigned i = 0; i < 3; ++i)
    g_block.assignments.push_back({g + "[" + std::to_string(i) + "]", chain_.tool_position(i, 0)});
  if (measurement_ == Measurement::Pose) {
    g_block.lines_before.push_back("T end_rotation[9];");
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        g_block.assignments.push_back({row_major("end_rotation", i, j, 3), chain_.end_frame(i, j)});
    g_block.lines_after.push_back("support::rotation_vector(end_rotation, " + g + " + 3);");
  }
  out.push_back({measurement_output, g_block});

  const std::size_t rows = static_cast<std::size_t>(measurement_rows(measurement_));
  const std::vector<std::vector<GiNaC::ex>> J_params = identification_jacobian();
  OutputBlock identification_block{
      J_g + " != nullptr",
      "identification Jacobian, " + std::to_string(rows) + " x " + std::to_string(free_.size()) + ", row-major",
      {}, {}, {}};
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < free_.size(); ++c)
      identification_block.assignments.push_back({row_major(J_g, r, c, free_.size()), J_params[r][c]});
  out.push_back({identification_output, identification_block});
  return out;
}

std::vector<unsigned> KinematicsCode::block_masks(const std::vector<MaskedBlock>& blocks) {
  std::vector<unsigned> masks;
  for (const MaskedBlock& b : blocks)
    if (std::find(masks.begin(), masks.end(), b.mask) == masks.end()) masks.push_back(b.mask);
  return masks;
}

std::vector<OutputBlock> KinematicsCode::blocks_with_mask(const std::vector<MaskedBlock>& blocks, unsigned mask) {
  std::vector<OutputBlock> out;
  for (const MaskedBlock& b : blocks)
    if (b.mask == mask) out.push_back(b.block);
  return out;
}

std::vector<OutputBlock> KinematicsCode::blocks_of(const std::vector<MaskedBlock>& blocks, unsigned mask) const {
  std::vector<OutputBlock> out;
  for (const MaskedBlock& b : blocks)
    if (b.mask & mask) out.push_back(b.block);
  return out;
}

std::vector<bool> KinematicsCode::per_pose_needed(unsigned mask) const {
  std::vector<bool> needed = needed_definitions(definitions_.definitions(), blocks_of(output_blocks(), mask));
  for (std::size_t i = 0; i < needed.size(); ++i) needed[i] = needed[i] && per_pose_[i];
  return needed;
}

std::vector<const symbolic::TrigDefinition*> KinematicsCode::joint_trig(const std::vector<bool>& needed) const {
  std::vector<const symbolic::TrigDefinition*> out;
  for (const symbolic::TrigDefinition& t : chain_.trig) {
    const auto c = static_cast<std::size_t>(definitions_.index_of(t.cosine));
    const auto s = static_cast<std::size_t>(definitions_.index_of(t.sine));
    if (needed[c] || needed[s]) out.push_back(&t);
  }
  return out;
}

std::vector<std::string> KinematicsCode::prepared_names() const {
  std::vector<std::string> names;
  for (const GiNaC::symbol& p : prepared_parameters_) names.push_back(p.get_name());
  const std::vector<symbolic::Definition>& defs = definitions_.definitions();
  for (std::size_t i = 0; i < defs.size(); ++i)
    if (prepared_[i]) names.push_back(defs[i].symbol.get_name());
  return names;
}

std::string KinematicsCode::prepared_members() const {
  const std::vector<std::string> names = prepared_names();
  return names.empty() ? "" : declarations(names, "  ", "");
}

EmittedCode KinematicsCode::prepare() const {
  EmittedCode out;
  std::string body;
  OperationCount copies;  // copies of parameters: nothing to count
  for (const GiNaC::symbol& p : prepared_parameters_)
    body += "  prep." + p.get_name() + " = " + prepare_printer_.print(p, copies) + ";\n";
  std::map<GiNaC::ex, const symbolic::TrigDefinition*, GiNaC::ex_is_less> trig_of;
  for (const symbolic::TrigDefinition& t : chain_.trig) {
    trig_of[t.cosine] = &t;
    trig_of[t.sine] = &t;
  }
  const std::vector<symbolic::Definition>& defs = definitions_.definitions();
  std::string origin;
  for (std::size_t i = 0; i < defs.size(); ++i) {
    if (!prepared_[i]) continue;
    const symbolic::Definition& d = defs[i];
    if (d.origin != origin) {
      body += "  // " + d.origin + "\n";
      origin = d.origin;
    }
    const auto trig = trig_of.find(d.symbol);
    if (trig == trig_of.end()) {
      body += statement("  ", "prep." + d.symbol.get_name() + " = ", prepare_printer_.print(d.value, out.count));
      continue;
    }
    if (!(d.symbol == trig->second->cosine)) continue;  // written with its cosine
    body += statement("  ", "sincos(", prepare_printer_.print(trig->second->angle, out.count) + ", prep." +
                                           trig->second->sine.get_name() + ", prep." +
                                           trig->second->cosine.get_name() + ")");
    out.count.trig_calls += 2;
  }
  out.text = body;
  return out;
}

// The per-pose definitions of one pose for the outputs of `mask`: the
// joints' sines and cosines from one support::sincos_all over a table of
// the joint angles, then the rest in order.
std::string KinematicsCode::pose_definitions(unsigned mask, OperationCount& count) const {
  const std::vector<symbolic::Definition>& defs = definitions_.definitions();
  std::vector<bool> needed = per_pose_needed(mask);
  const std::vector<const symbolic::TrigDefinition*> pose_trig = joint_trig(needed);
  std::string text;
  if (!pose_trig.empty()) {
    std::vector<std::string> angles;
    for (const symbolic::TrigDefinition* t : pose_trig) angles.push_back(pose_printer_.print(t->angle, count));
    count.trig_calls += 2 * static_cast<int>(pose_trig.size());
    const std::string n = std::to_string(pose_trig.size());
    text += "  // Sines and cosines of the joint angles.\n";
    text += braced_declaration("const T joint_angle[" + n + "] = ", angles, "  ");
    text += "  T joint_sine[" + n + "], joint_cosine[" + n + "];\n";
    text += "  support::sincos_all(joint_angle, joint_sine, joint_cosine);\n";
    for (std::size_t j = 0; j < pose_trig.size(); ++j)
      for (const auto& [symbol, table] : {std::pair{pose_trig[j]->cosine, "joint_cosine"}, std::pair{pose_trig[j]->sine, "joint_sine"}}) {
        const auto i = static_cast<std::size_t>(definitions_.index_of(symbol));
        if (!needed[i]) continue;
        text += "  const T " + symbol.get_name() + " = " + table + "[" + std::to_string(j) + "];\n";
        needed[i] = false;
      }
  }
  return text + emit_definitions(defs, needed, pose_printer_, "  ", count);
}

std::string KinematicsCode::evaluate() const {
  OperationCount count;
  std::string body = pose_definitions(all_outputs, count);
  const std::vector<MaskedBlock> blocks = output_blocks();
  for (unsigned block_mask : block_masks(blocks)) {
    body += "  if constexpr (" + mask_condition(block_mask) + ") {\n";
    body += emit_blocks(blocks_with_mask(blocks, block_mask), pose_printer_, "    ", count);
    body += "  }\n";
  }
  std::string prologue =
      mentions(body, "cos(") || mentions(body, "sin(")
          ? "  using support::math::cos;\n  using support::math::sin;\n"  // the support header's, not <cmath>
          : "";
  if (!mentions(body, "q[")) prologue += "  (void)q;\n";
  if (!mentions(body, "prep.")) prologue += "  (void)prep;\n";
  return prologue + body;
}

// The arithmetic the outputs of `mask` need (evaluate() writes out that of
// every output, and the compiler drops the rest), and the sines and
// cosines of every joint angle in evaluate()'s table: one vectorised loop
// computes them all.
OperationCount KinematicsCode::cost(unsigned mask) const {
  OperationCount count;
  pose_definitions(mask, count);
  emit_blocks(blocks_of(output_blocks(), mask), pose_printer_, "", count);
  count.trig_calls = 2 * static_cast<int>(joint_trig(per_pose_needed(all_outputs)).size());
  return count;
}

OperationCount KinematicsCode::batch_cost(unsigned mask) const {
  OperationCount count;
  batch_body(&count, mask);
  return count;
}

std::string KinematicsCode::evaluate_batch() const { return batch_body(nullptr, all_outputs); }

// The batch evaluation for the outputs of `mask`; with `count`, that of the
// mask alone is counted (the text is the same for every mask). It is the
// body of a loop over the poses, Lanes<T>::count at a time: every value is
// a lane vector V, and each output is written from its values' vectors by
// a support::LaneWriter.
std::string KinematicsCode::batch_body(OperationCount* count, unsigned mask) const {
  OperationCount ignored;
  OperationCount& ops = count != nullptr ? *count : ignored;
  const std::vector<symbolic::Definition>& defs = definitions_.definitions();
  const std::vector<bool> needed = per_pose_needed(all_outputs);
  const std::vector<bool> counted = per_pose_needed(mask);
  const std::vector<const symbolic::TrigDefinition*> pose_trig = joint_trig(needed);
  SymbolText from_table;  // per-pose sin/cos -> its element of the lanes' tables
  for (std::size_t j = 0; j < pose_trig.size(); ++j) {
    from_table[pose_trig[j]->cosine] = "joint_cosine[" + std::to_string(j) + "]";
    from_table[pose_trig[j]->sine] = "joint_sine[" + std::to_string(j) + "]";
  }
  std::vector<bool> each_pose(defs.size()), each_pose_counted(defs.size());
  for (std::size_t i = 0; i < defs.size(); ++i) {
    each_pose[i] = needed[i] && !from_table.count(defs[i].symbol);
    each_pose_counted[i] = counted[i] && !from_table.count(defs[i].symbol);
  }

  // The angles go into one table whose sines and cosines one loop computes
  // (support::sincos_lanes): a single copy of the polynomial per evaluation
  // to compile, however many joints there are.
  std::string trig_body;
  if (!pose_trig.empty()) {
    std::vector<std::string> angles;
    for (const symbolic::TrigDefinition* t : pose_trig) {
      OperationCount angle_count;
      angles.push_back(block_printer_.print(t->angle, angle_count));
      const bool used = counted[static_cast<std::size_t>(definitions_.index_of(t->cosine))] ||
                        counted[static_cast<std::size_t>(definitions_.index_of(t->sine))];
      if (used) {
        ops.additions += angle_count.additions;
        ops.trig_calls += 2;  // polynomial, not library, sin and cos
      }
    }
    const std::string n = std::to_string(pose_trig.size());
    trig_body += "    // Sines and cosines of the joint angles.\n";
    trig_body += braced_declaration("const V joint_angle[" + n + "] = ", angles, "    ");
    trig_body += "    V joint_sine[" + n + "], joint_cosine[" + n + "];\n";
    trig_body += "    support::sincos_lanes(joint_angle, joint_sine, joint_cosine);\n";
  }
  std::string compute_body;
  for (const symbolic::TrigDefinition* t : pose_trig)
    for (const GiNaC::symbol& s : {t->cosine, t->sine})
      if (needed[static_cast<std::size_t>(definitions_.index_of(s))])
        compute_body += "    const V " + s.get_name() + " = " + from_table[s] + ";\n";
  compute_body += emit_definitions(defs, each_pose, block_printer_, "    ", ignored, "V");
  emit_definitions(defs, each_pose_counted, block_printer_, "", ops);

  // The number of elements per pose of each output, from which
  // support::BatchLayout places pose i's elements.
  const std::map<std::string, std::string> elements_per_pose = {
      {"rotation", "9"},
      {"position", "3"},
      {"J_pose_q", "6 * dof"},
      {"g", "measurement_size"},
      {"J_g_params", "measurement_size * parameter_count"},
      {"flange", "3"},
  };
  // Each output's values as lane vectors: a per-pose definition by its
  // name, anything else declared in the output's block (a value that does
  // not vary from pose to pose broadcast to every lane), then written in
  // groups of 4 consecutive elements, which the writer transposes.
  const std::vector<MaskedBlock> blocks = output_blocks();
  std::set<GiNaC::ex, GiNaC::ex_is_less> values_counted;
  std::string output_body;
  for (unsigned block_mask : block_masks(blocks)) {
    output_body += "    if constexpr (" + mask_condition(block_mask) + ") {\n";
    for (const MaskedBlock& masked : blocks) {
      if (masked.mask != block_mask || masked.block.assignments.empty()) continue;
      const std::vector<Assignment>& assignments = masked.block.assignments;
      const std::string output = assignments.front().target.substr(0, assignments.front().target.find('['));
      std::string declared;
      std::vector<std::string> operands, rotation_operands;
      for (const Assignment& a : assignments) {
        const std::string array = a.target.substr(0, a.target.find('['));
        const std::string element = a.target.substr(array.size() + 1, a.target.size() - array.size() - 2);
        OperationCount value_count;
        const std::string value = block_printer_.print(a.value, value_count);
        if ((block_mask & mask) != 0u && values_counted.insert(a.value).second) ops += value_count;
        std::string operand = value;
        const bool varying = varies(a.value);
        if (!(GiNaC::is_a<GiNaC::symbol>(a.value) && varying)) {
          operand = array + "_" + element;
          declared += statement("        ", "const V " + operand + " = ",
                                varying ? value : "V{} + " + value);
        }
        (array == output ? operands : rotation_operands).push_back(operand);
      }
      output_body += "      if (" + output + " != nullptr) {\n" + declared;
      output_body += "        support::LaneWriter<T, " + elements_per_pose.at(output) + ", lanes, Layout> to{" +
                     output + ", start, poses, layout};\n";
      for (std::size_t e = 0; e < operands.size();) {
        const std::size_t group = operands.size() - e >= 4 ? 4 : operands.size() - e >= 2 ? 2 : 1;
        std::string call = "to.put(" + std::to_string(e);
        for (std::size_t k = e; k < e + group; ++k) call += ", " + operands[k];
        output_body += statement("        ", "", call + ")");
        e += group;
      }
      if (!rotation_operands.empty()) {  // a pose measurement's rotation vector, from the end frame
        output_body += braced_declaration("const V end_rotation[9] = ", rotation_operands, "        ");
        output_body += "        to.put_rotation_vector(" + std::to_string(operands.size()) + ", end_rotation);\n";
      }
      output_body += "      }\n";
    }
    output_body += "    }\n";
  }

  std::string gather;
  for (std::size_t j = 0; j < chain_.joints.size(); ++j) {
    const std::string name = "joint_value_" + std::to_string(j);
    if (!mentions(trig_body + compute_body + output_body, name)) continue;
    gather += "    V " + name + ";\n    support::gather(" + name + ", q + start * dof" +
              (j == 0 ? std::string() : " + " + std::to_string(j)) + ", dof, poses);\n";
  }
  std::string text = (gather.empty() ? "" : "    // The joint values of the lanes' poses.\n" + gather) + trig_body +
                     compute_body + output_body;
  if (gather.empty()) text += "    (void)q;\n";
  if (!mentions(text, "prep.")) text += "    (void)prep;\n";
  for (const char* output : {"rotation", "position", "J_pose_q", "g", "J_g_params", "flange"})
    if (!mentions(text, std::string(output) + " != nullptr")) text += "    (void)" + std::string(output) + ";\n";
  return text;
}

}  // namespace kinsynth
