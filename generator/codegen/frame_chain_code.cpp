#include "codegen/frame_chain_code.hpp"

#include <algorithm>

#include "codegen/braced_list.hpp"
#include "codegen/cpp_printer.hpp"
#include "codegen/kinematics_code.hpp"
#include "model/notation.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace kinsynth {
namespace {

std::string axis_text(const Factor& f) { return std::to_string(static_cast<int>(f.motion.axis)); }

// A numeric rotation as quarter turns (1, 2 or 3) when its snapped cosine
// and sine are 0 and +-1; 0 when it is none of them, -1 when it is the
// identity.
int quarter_turns(const symbolic::NumericCosSin& cs) {
  if (cs.cosine == 1.0 && cs.sine == 0.0) return -1;
  if (cs.cosine == 0.0 && cs.sine == 1.0) return 1;
  if (cs.cosine == -1.0 && cs.sine == 0.0) return 2;
  if (cs.cosine == 0.0 && cs.sine == -1.0) return 3;
  return 0;
}

// The statement applying a factor that is not a joint to `frame`: a
// numeric value folded in (a quarter turn without multiplications), a free
// one as `value` (a translation) or `cosine` and `sine` (a rotation).
std::string factor_statement(const Factor& f, const std::string& frame, bool numeric, double number,
                             const std::string& value, const std::string& cosine, const std::string& sine,
                             OperationCount& count) {
  const std::string axis = axis_text(f);
  if (f.motion.motion == Motion::Translation) {
    count.multiplications += 3;
    count.additions += 3;
    return "  support::translate<" + axis + ">(" + frame + ", " + (numeric ? scalar_literal(number) : value) + ");\n";
  }
  if (!numeric) {
    count.multiplications += 12;
    count.additions += 6;
    return "  support::rotate<" + axis + ">(" + frame + ", " + cosine + ", " + sine + ");\n";
  }
  const symbolic::NumericCosSin cs = symbolic::numeric_cos_sin(number);
  if (const int quarters = quarter_turns(cs); quarters > 0) {
    count.additions += quarters == 2 ? 6 : 3;
    return "  support::rotate_quarters<" + axis + ", " + std::to_string(quarters) + ">(" + frame + ");\n";
  }
  count.multiplications += 12;
  count.additions += 6;
  return "  support::rotate<" + axis + ">(" + frame + ", " + scalar_literal(cs.cosine) + ", " +
         scalar_literal(cs.sine) + ");\n";
}

bool is_identity(const Factor& f, double value) {
  if (f.motion.motion == Motion::Translation) return value == 0.0;
  return quarter_turns(symbolic::numeric_cos_sin(value)) == -1;
}

}  // namespace

FrameChainCode::FrameChainCode(const Model& model, Measurement measurement, const std::vector<std::string>& prepared)
    : model_(model), measurement_(measurement), free_(model.free_parameters()) {
  const auto has = [&](const std::string& name) {
    return std::find(prepared.begin(), prepared.end(), name) != prepared.end();
  };
  std::vector<int> column_of(model.parameter_count(), -1);
  for (std::size_t c = 0; c < free_.size(); ++c) column_of[free_[c]] = static_cast<int>(c);
  const auto parameter_value = [&](std::size_t i) {
    Value v;
    if (model.parameters[i].fixed) {
      v.number = model.parameters[i].nominal;
    } else {
      v.numeric = false;
      v.column = column_of[i];
    }
    return v;
  };
  bool joint_seen = false;
  for (const Factor& f : model.factors) {
    Step step;
    step.factor = &f;
    if (f.kind == Factor::Kind::Constant) step.value.number = f.value;
    if (f.kind == Factor::Kind::Parameter) step.value = parameter_value(f.index);
    if (f.kind == Factor::Kind::Joint) {
      step.value = parameter_value(model.joints[f.index].offset);
      joint_seen = true;
    }
    const bool identity = step.value.numeric && f.kind != Factor::Kind::Joint && is_identity(f, step.value.number);
    if (identity) continue;
    if (!joint_seen) {
      if (!step.value.numeric) {
        // A translation's column is its axis; a rotation's also needs its origin.
        step.base_motion = base_motion_size_;
        base_motion_size_ += is_rotation(step) ? 6 : 3;
        // The sine and cosine Prepared already has, if it has them.
        const std::string name = name_of(step);
        if (is_rotation(step) && has("c_" + name) && has("s_" + name)) {
          step.prepared_cosine = "prep.c_" + name;
          step.prepared_sine = "prep.s_" + name;
        }
      }
      base_.push_back(step);
      continue;
    }
    if (!step.value.numeric) {
      const std::string name = name_of(step);
      const auto slot = [&] { return "prep.frame_constants[" + std::to_string(constant_count_++) + "]"; };
      if (f.kind != Factor::Kind::Joint && is_rotation(step)) {
        const bool kept = has("c_" + name) && has("s_" + name);
        step.prepared_cosine = kept ? "prep.c_" + name : slot();
        step.prepared_sine = kept ? "prep.s_" + name : slot();
        step.own_constants = !kept;
      } else {
        step.prepared_value = has(name) ? "prep." + name : slot();
        step.own_constants = !has(name);
      }
    }
    chain_.push_back(step);
  }
}

std::string FrameChainCode::name_of(const Step& s) const {
  return model_.parameters[free_[static_cast<std::size_t>(s.value.column)]].name;
}

std::string FrameChainCode::base_motion_slot(const Step& s, int offset) {
  return "prep.base_motions + " + std::to_string(s.base_motion + offset);
}

std::string FrameChainCode::prepared_members() const {
  std::string text;
  if (constant_count_ > 0) text += "  T frame_constants[" + std::to_string(constant_count_) + "];\n";
  if (!base_.empty()) text += "  T base_frame[12];\n";
  if (base_motion_size_ > 0) text += "  T base_motions[" + std::to_string(base_motion_size_) + "];\n";
  if (text.empty()) return text;
  return "  // For evaluate(): parameter values it reads, the frame before the first joint\n"
         "  // and the axes and origins of the free factors before it.\n" +
         text;
}

EmittedCode FrameChainCode::prepare() const {
  EmittedCode out;
  const auto param = [](const Value& v) { return "params[" + std::to_string(v.column) + "]"; };
  std::string text;
  if (constant_count_ > 0) text += "  // The parameter values evaluate() reads.\n";
  for (const Step& s : chain_) {
    if (!s.own_constants) continue;
    if (!s.prepared_cosine.empty()) {
      text += statement("  ", "sincos(", param(s.value) + ", " + s.prepared_sine + ", " + s.prepared_cosine + ")");
      out.count.trig_calls += 2;
    } else {
      text += "  " + s.prepared_value + " = " + param(s.value) + ";\n";
    }
  }
  if (base_.empty()) {
    out.text = text;
    return out;
  }
  std::string labels;
  for (const Step& s : base_) labels += (labels.empty() ? "" : " ") + factor_label(model_, *s.factor);
  text += "  // The frame before the first joint: " + labels + ".\n";
  text += "  support::Frame<T, support::Components<T>> base = support::identity_frame<T, support::Components<T>>();\n";
  for (const Step& s : base_) {
    const std::string axis = axis_text(*s.factor);
    if (s.base_motion >= 0) {  // its axis (and a rotation's origin), for the identification Jacobian
      text += "  support::store(base.axis[" + axis + "], " + base_motion_slot(s, 0) + ");\n";
      if (is_rotation(s)) text += "  support::store(base.origin, " + base_motion_slot(s, 3) + ");\n";
    }
    std::string cosine = s.prepared_cosine, sine = s.prepared_sine;
    if (!s.value.numeric && is_rotation(s) && cosine.empty()) {
      cosine = "c_" + name_of(s), sine = "s_" + name_of(s);
      text += "  T " + cosine + "{}, " + sine + "{};\n";
      text += "  sincos(" + param(s.value) + ", " + sine + ", " + cosine + ");\n";
      out.count.trig_calls += 2;
    }
    text += factor_statement(*s.factor, "base", s.value.numeric, s.value.number, s.value.numeric ? "" : param(s.value),
                             cosine, sine, out.count);
  }
  text += "  support::store_frame(base, prep.base_frame);\n";
  out.text = text;
  return out;
}

std::string FrameChainCode::evaluate() const {
  OperationCount ignored;
  return body(pose_output | flange_output | joint_jacobian_output | measurement_output | identification_output,
              ignored);
}

OperationCount FrameChainCode::cost(unsigned mask) const {
  OperationCount count;
  body(mask, count);
  return count;
}

// The text is the same for every mask; `count` gets the operations of the
// outputs of `mask`.
std::string FrameChainCode::body(unsigned mask, OperationCount& count) const {
  const bool joint_jacobian = (mask & joint_jacobian_output) != 0;
  const bool identification = (mask & identification_output) != 0;
  std::string text;
  // The joint angles of the revolute joints, into one sincos_all.
  std::vector<std::string> angles;
  std::vector<int> trig_row(model_.dof(), -1);
  const auto joint_value = [&](const Step& s) {
    const std::string q = "q[" + std::to_string(s.factor->index) + "]";
    if (!s.value.numeric) {
      ++count.additions;
      return s.prepared_value + " + " + q;
    }
    if (s.value.number == 0.0) return q;
    ++count.additions;
    return scalar_literal(s.value.number) + " + " + q;
  };
  for (const Step& s : chain_)
    if (s.factor->kind == Factor::Kind::Joint && is_rotation(s)) {
      trig_row[s.factor->index] = static_cast<int>(angles.size());
      angles.push_back(joint_value(s));
    }
  if (!angles.empty()) {
    const std::string n = std::to_string(angles.size());
    count.trig_calls += 2 * static_cast<int>(angles.size());
    text += "  // Sines and cosines of the joint angles.\n";
    text += braced_declaration("const T joint_angle[" + n + "] = ", angles, "  ");
    text += "  T joint_sine[" + n + "], joint_cosine[" + n + "];\n";
    text += "  support::sincos_all(joint_angle, joint_sine, joint_cosine);\n";
  }
  text += "  constexpr bool joint_jacobian = (Outputs & support::joint_jacobian) != 0u;\n";
  text += "  support::JointAxes<T, dof> joints;  // for the joint Jacobian\n";
  text += "  (void)joints;\n";

  // The identification Jacobian's columns, in column order: each free
  // factor's axis (and, for a rotation, origin), named after its parameter.
  std::vector<std::pair<int, std::string>> columns;
  const auto record_motion = [&](const Step& s, const std::string& axis, const std::string& origin) {
    const std::string name = name_of(s);
    text += "  const support::Column<T> axis_" + name + " = " + axis + ";\n";
    if (is_rotation(s)) text += "  const support::Column<T> origin_" + name + " = " + origin + ";\n";
    const std::string store = "support::store_" + std::string(is_rotation(s) ? "rotation" : "translation") +
                              "_column<measurement_size, parameter_count>(J_g_params, " +
                              std::to_string(s.value.column) + ", axis_" + name;
    columns.emplace_back(s.value.column, store + (is_rotation(s) ? ", origin_" + name + ", tool)" : ")"));
    if (is_rotation(s) && identification) {
      count.multiplications += 6;
      count.additions += 6;
    }
  };
  for (const Step& s : base_)
    if (s.base_motion >= 0) {
      record_motion(s, "support::load_column(" + base_motion_slot(s, 0) + ")",
                    "support::load_column(" + base_motion_slot(s, 3) + ")");
    }

  bool started = false;
  const auto start = [&](const std::string& initial) {
    text += "  support::Frame<T> f = " + initial + ";\n";
    started = true;
  };
  if (!base_.empty()) start("support::load_frame(prep.base_frame)");
  for (const Step& s : chain_) {
    const Factor& f = *s.factor;
    const std::string axis = axis_text(f);
    text += "  // " + factor_label(model_, f) + "\n";
    if (f.kind == Factor::Kind::Joint) {
      const std::string j = std::to_string(f.index);
      if (is_rotation(s)) {
        const std::string row = std::to_string(trig_row[f.index]);
        const std::string c = "joint_cosine[" + row + "]", sn = "joint_sine[" + row + "]";
        if (!started) {
          start("support::rotation_frame<" + axis + ">(" + c + ", " + sn + ")");
          ++count.additions;  // -sine
        } else {
          text += "  support::rotate<" + axis + ">(f, " + c + ", " + sn + ");\n";
          count.multiplications += 12;
          count.additions += 6;
        }
      } else {
        if (!started) start("support::identity_frame<T>()");
        text += "  support::translate<" + axis + ">(f, " + joint_value(s) + ");\n";
        count.multiplications += 3;
        count.additions += 3;
      }
      text += "  if constexpr (joint_jacobian) support::record_joint<" + axis + ">(joints, " + j + ", f);\n";
      // A turn about (a slide along) the joint's own axis leaves that axis
      // and the origin (the axis) where they were.
      if (!s.value.numeric) record_motion(s, "f.axis[" + axis + "]", "f.origin");
      continue;
    }
    if (!started) start("support::identity_frame<T>()");
    if (!s.value.numeric) record_motion(s, "f.axis[" + axis + "]", "f.origin");
    text += factor_statement(f, "f", s.value.numeric, s.value.number, s.prepared_value, s.prepared_cosine,
                             s.prepared_sine, count);
  }
  if (!started) start("support::identity_frame<T>()");

  // The tool point, which every output but the flange needs.
  text += "  support::Column<T> tool = f.origin;\n";
  const Eigen::Vector3d tool = model_.tool_point_or_origin();
  const bool tool_needed = (mask & ~flange_output) != 0;
  std::string moves;
  for (int a = 0; a < 3; ++a) {
    if (tool[a] == 0.0) continue;
    moves += "    support::move_along(tool, f.axis[" + std::to_string(a) + "], " + scalar_literal(tool[a]) + ");\n";
    if (tool_needed) {
      count.multiplications += 3;
      count.additions += 3;
    }
  }
  if (!moves.empty()) text += "  if constexpr ((Outputs & ~support::flange) != 0u) {\n" + moves + "  }\n";
  // Every joint's column as a revolute one's (a lever and a cross product),
  // then a prismatic joint's replaced: what the code performs.
  if (joint_jacobian) {
    count.multiplications += 6 * static_cast<int>(model_.dof());
    count.additions += 6 * static_cast<int>(model_.dof());
  }
  text +=
      "  if constexpr ((Outputs & (support::pose | support::flange)) != 0u) {\n"
      "    if (rotation != nullptr) support::store_rotation(f, rotation);\n"
      "  }\n"
      "  if constexpr ((Outputs & support::pose) != 0u) {\n"
      "    if (position != nullptr) support::store(tool, position);\n"
      "  }\n"
      "  if constexpr ((Outputs & support::flange) != 0u) {\n"
      "    if (flange != nullptr) support::store(f.origin, flange);\n"
      "  }\n"
      "  if constexpr (joint_jacobian) {\n"
      "    if (J_pose_q != nullptr) {\n"
      "      support::store_joint_jacobian(joints, tool, J_pose_q);\n";
  for (const Joint& j : model_.joints)
    if (j.type == JointType::Prismatic)
      text += "      support::set_prismatic_column(joints, " + std::to_string(&j - model_.joints.data()) +
              ", J_pose_q);\n";
  text +=
      "    }\n"
      "  }\n"
      "  if constexpr ((Outputs & support::measurement) != 0u) {\n"
      "    if (g != nullptr) {\n"
      "      support::store(tool, g);\n";
  if (measurement_ == Measurement::Pose)
    text +=
        "      T end_rotation[9];\n"
        "      support::store_rotation(f, end_rotation);\n"
        "      support::rotation_vector(end_rotation, g + 3);\n";
  text +=
      "    }\n"
      "  }\n";
  std::sort(columns.begin(), columns.end());
  if (!columns.empty()) {
    text += "  if constexpr ((Outputs & support::identification) != 0u) {\n    if (J_g_params != nullptr) {\n";
    for (const auto& [column, call] : columns) text += statement("      ", "", call);
    text += "    }\n  }\n";
  } else {
    text += "  (void)J_g_params;\n";
  }
  if (!mentions(text, "q[")) text = "  (void)q;\n" + text;
  if (!mentions(text, "prep.")) text = "  (void)prep;\n" + text;
  return text;
}

}  // namespace kinsynth
