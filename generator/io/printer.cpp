#include "io/printer.hpp"

#include <fmt/format.h>

#include "model/notation.hpp"

namespace kinsynth {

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
