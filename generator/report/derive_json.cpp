#include "report/derive_json.hpp"

#include <sstream>

#include "model/notation.hpp"
#include "report/json_writer.hpp"

namespace kinsynth {
namespace {

std::string text(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

// Rows of expressions.
void matrix(JsonWriter& j, const char* name, const GiNaC::matrix& m) {
  j.key(name).begin_array();
  for (unsigned r = 0; r < m.rows(); ++r) {
    j.begin_array();
    for (unsigned c = 0; c < m.cols(); ++c) j.value(text(m(r, c)));
    j.end_array();
  }
  j.end_array();
}

const char* kind_name(symbolic::OptimalityCondition::Kind k) {
  switch (k) {
    case symbolic::OptimalityCondition::Kind::Stationary: return "stationary";
    case symbolic::OptimalityCondition::Kind::Grows: return "grows";
    case symbolic::OptimalityCondition::Kind::CentreFree: return "centre-free";
  }
  return "stationary";
}

}  // namespace

std::string derive_json(const Model& model, const std::string& measure, bool normalised,
                        const symbolic::DerivedInformation& d) {
  JsonWriter j;
  j.begin_object();
  j.members({{"model", model.name}, {"chain", format_chain(model)}, {"measure", measure}, {"normalised", normalised}});
  j.key("parameters").value(d.parameters);
  j.key("per_configuration").begin_array();
  for (std::size_t k = 0; k < d.per_configuration.size(); ++k)
    j.object({{"symbol", d.per_configuration[k].get_name()}, {"meaning", d.per_configuration_meaning[k]}});
  j.end_array();
  j.key("lengths").begin_array();
  for (std::size_t k = 0; k < d.lengths.size(); ++k)
    j.object({{"symbol", d.lengths[k].get_name()}, {"nominal", d.length_values[k]}});
  j.end_array();
  j.key("sums").begin_array();
  for (const symbolic::PlanSum& s : d.sums) j.object({{"symbol", s.symbol.get_name()}, {"monomial", text(s.monomial)}});
  j.end_array();
  matrix(j, "jacobian", d.jacobian);
  matrix(j, "information", d.information);
  j.key("determinant").value(text(d.factored));
  if (!d.centred.empty()) j.key("centred_determinant").value(text(d.centred_factored));
  j.key("conditions").begin_array();
  for (const symbolic::OptimalityCondition& c : d.conditions)
    j.object({{"kind", kind_name(c.kind)}, {"text", c.text}, {"latex", c.latex}});
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace kinsynth
