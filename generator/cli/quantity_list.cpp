#include "cli/quantity_list.hpp"

#include <cmath>

#include "cli/command_error.hpp"
#include "model/value_range.hpp"
#include "parse/lexer.hpp"
#include "model/notation.hpp"
#include "parse/units.hpp"

namespace kinsynth::cli {

namespace {

// One unit at the end of a list applies to every value: "20,10,50mm" is
// 20 mm, 10 mm, 50 mm, never 20 m and 10 m. Any other mix of values with
// and without units is refused, except zeros, which need no unit.
void apply_list_units(std::vector<QuantityText>& values, const std::string& text, const std::string& what) {
  if (values.size() < 2) return;
  std::size_t with_unit = 0;
  for (const QuantityText& v : values) with_unit += v.dimension.has_value();
  if (with_unit == 0 || with_unit == values.size()) return;
  if (with_unit == 1 && values.back().dimension) {
    for (QuantityText& v : values) {
      v.dimension = values.back().dimension;
      v.to_si = values.back().to_si;
    }
    return;
  }
  for (const QuantityText& v : values)
    if (!v.dimension && v.value != 0)
      throw CommandError(what + ": '" + text + "' mixes values with and without units; give every value its unit, "
                         "none (metres and radians), or one unit at the end for all (e.g. 20,10,50mm)");
}

}  // namespace

std::vector<QuantityText> parse_quantity_list(const std::string& text, const std::string& what) {
  std::vector<Token> tokens;
  try {
    tokens = tokenize_line(text, what, 1);
    reject_empty_fields(tokens, what, 1);
  } catch (const ParseError& e) {
    throw CommandError(what + ": " + e.message() + " at character " + std::to_string(e.where().column) +
                       " of '" + text + "'");
  }
  std::vector<QuantityText> out;
  for (std::size_t i = 0; tokens[i].kind != Token::Kind::End; ++i) {
    const Token& t = tokens[i];
    if (t.kind == Token::Kind::Punct && t.text == ",") continue;
    if (t.kind != Token::Kind::Number)
      throw CommandError(what + ": expected a number at character " + std::to_string(t.column) + " of '" +
                         text + "', found '" + t.text + "'");
    QuantityText q{t.number, std::nullopt, 1.0};
    if (tokens[i + 1].kind == Token::Kind::Word) {
      const Token& u = tokens[++i];
      const auto unit = find_unit(u.text);
      if (!unit) throw CommandError(what + ": unknown unit '" + u.text + "' (expected m, cm, mm, rad or deg)");
      q.dimension = unit->dimension;
      q.to_si = unit->to_si;
    }
    if (!(std::abs(q.value * q.to_si) <= max_model_magnitude))
      throw CommandError(what + ": value '" + t.text + "' is out of range: lengths and angles lie within +-" +
                         format_number(max_model_magnitude) + " (m or rad)");
    out.push_back(q);
  }
  apply_list_units(out, text, what);
  return out;
}

Eigen::VectorXd parse_joint_values(const Model& model, const std::string& text) {
  const auto values = parse_quantity_list(text, "--q");
  if (values.size() != model.dof())
    throw CommandError("--q: " + std::to_string(model.dof()) + " joint values expected for " +
                       (model.name.empty() ? std::string("the model") : model.name) + ", got " +
                       std::to_string(values.size()));
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Joint& j = model.joints[i];
    const Motion dim = j.type == JointType::Revolute ? Motion::Rotation : Motion::Translation;
    if (values[i].dimension && *values[i].dimension != dim)
      throw CommandError("--q: joint " + j.variable + " takes " + std::string(dimension_name(dim)) +
                         " (units " + std::string(unit_names(dim)) + ")");
    q[static_cast<Eigen::Index>(i)] = values[i].value * values[i].to_si;
  }
  return q;
}

Eigen::Vector3d parse_point(const std::string& text, const std::string& what) {
  const auto values = parse_quantity_list(text, what);
  if (values.size() != 3) throw CommandError(what + ": three coordinates x,y,z expected, got " + std::to_string(values.size()));
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) {
    if (values[static_cast<std::size_t>(i)].dimension == Motion::Rotation)
      throw CommandError(what + ": coordinates are lengths (m, cm, mm)");
    p[i] = values[static_cast<std::size_t>(i)].value * values[static_cast<std::size_t>(i)].to_si;
  }
  return p;
}

}  // namespace kinsynth::cli
