#include "io/printer.hpp"

#include <charconv>

#include <fmt/format.h>

namespace kinsynth {
namespace {

constexpr const char* kFixedMark = "\xC2\xB0";

}  // namespace

std::string format_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string format_chain(const Model& model) {
  std::string out;
  const auto& fs = model.factors;
  for (std::size_t k = 0; k < fs.size();) {
    if (!out.empty()) out += ' ';
    const Factor& f = fs[k];
    if (f.kind == Factor::Kind::Joint) {
      const Joint& j = model.joints[f.index];
      out += elementary_name(f.motion) + "(" + j.variable + ")";
      if (model.parameters[j.offset].fixed) out += kFixedMark;
      ++k;
      continue;
    }
    if (f.kind == Factor::Kind::Constant) {
      out += elementary_name(f.motion) + "(" + format_number(f.value) + ")";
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
      if (!all_fixed && model.parameters[fs[i].index].fixed) out += kFixedMark;
    }
    out += "]_" + std::to_string(block);
    if (all_fixed) out += kFixedMark;
    k = end;
  }
  return out;
}

std::string print_model(const Model& model) {
  std::string out;
  if (!model.name.empty()) out += "robot " + model.name + "\n";
  out += "chain " + format_chain(model) + "\n";
  for (const Parameter& p : model.parameters)
    if (p.nominal != 0.0) out += p.name + " = " + format_number(p.nominal) + "\n";
  for (const Joint& j : model.joints)
    out += "limits " + j.variable + " " + format_number(j.lower) + " " + format_number(j.upper) + "\n";
  if (model.tool_point) {
    const auto& t = *model.tool_point;
    out += fmt::format("tool {} {} {}\n", format_number(t.x()), format_number(t.y()), format_number(t.z()));
  }
  return out;
}

}  // namespace kinsynth
