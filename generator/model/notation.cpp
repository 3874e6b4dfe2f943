#include "model/notation.hpp"

#include <charconv>

namespace kinsynth {
namespace {

// The paper's degree mark for a fixed parameter, in UTF-8.
constexpr const char* fixed_mark = "\xC2\xB0";

std::string joint_label(const Model& model, const Factor& f) {
  return elementary_name(f.motion) + "(" + model.joints[f.index].variable + ")";
}

std::string constant_label(const Factor& f) { return elementary_name(f.motion) + "(" + format_number(f.value) + ")"; }

}  // namespace

std::string format_number(double v) {
  // A negative zero (a product such as -1 * 0) is written as 0: its sign
  // means nothing for a length or an angle, and "-0" reads as a deviation.
  if (v == 0.0) v = 0.0;
  // 32 characters hold the longest shortest form, -2.2250738585072014e-308.
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string format_joint_values(const Model& model, const Eigen::VectorXd& q) {
  std::string text;
  for (std::size_t j = 0; j < model.dof() && static_cast<Eigen::Index>(j) < q.size(); ++j)
    text += (j ? ", " : "") + model.joints[j].variable + " = " + format_number(q[static_cast<Eigen::Index>(j)]);
  return text;
}

std::string factor_label(const Model& model, const Factor& f) {
  switch (f.kind) {
    case Factor::Kind::Joint:
      return joint_label(model, f);
    case Factor::Kind::Parameter: {
      const Parameter& p = model.parameters[f.index];
      return p.name + (p.fixed ? "(fixed)" : "");
    }
    case Factor::Kind::Constant:
      return constant_label(f);
  }
  return elementary_name(f.motion);
}

std::string format_chain(const Model& model) {
  std::string out;
  const auto& fs = model.factors;
  for (std::size_t k = 0; k < fs.size();) {
    if (!out.empty()) out += ' ';
    const Factor& f = fs[k];
    if (f.kind == Factor::Kind::Joint) {
      out += joint_label(model, f);
      if (model.parameters[model.joints[f.index].offset].fixed) out += fixed_mark;
      ++k;
      continue;
    }
    if (f.kind == Factor::Kind::Constant) {
      out += constant_label(f);
      ++k;
      continue;
    }
    const int block = model.parameters[f.index].block;
    std::size_t end = k;
    bool all_fixed = true;
    while (end < fs.size() && fs[end].kind == Factor::Kind::Parameter &&
           model.parameters[fs[end].index].block == block) {
      all_fixed = all_fixed && model.parameters[fs[end].index].fixed;
      ++end;
    }
    out += '[';
    for (std::size_t i = k; i < end; ++i) {
      if (i > k) out += ' ';
      out += elementary_name(fs[i].motion);
      if (!all_fixed && model.parameters[fs[i].index].fixed) out += fixed_mark;
    }
    out += "]_" + std::to_string(block);
    if (all_fixed) out += fixed_mark;
    k = end;
  }
  return out;
}

}  // namespace kinsynth
