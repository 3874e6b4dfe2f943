#include "report/analysis_json.hpp"

#include "report/json_writer.hpp"
#include "model/notation.hpp"

namespace kinsynth {
namespace {

void write_formula(JsonWriter& w, const IdentifiabilityAnalysis& a) {
  const ClosedForm& f = a.formula;
  w.key("formula").begin_object();
  w.key("name").value(f.name).key("expression").value(f.expression).key("source").value(f.source);
  w.key("value").value(f.value).key("r").value(f.revolute).key("p").value(f.prismatic);
  if (observed_quantity(a.measurement.kind) == Measurement::Position) {
    w.key("s").value(f.singular).key("singular_joints").begin_array();
    for (const std::string& j : f.singular_joints) w.value(j);
    w.end_array();
  }
  w.key("agrees").value(a.formula_agrees);
  if (!a.formula_agrees) w.key("note").value(a.formula_note);
  w.end_object();
}

void write_decision(JsonWriter& w, const RankDecision& d) {
  w.key("singular_values").begin_array();
  for (Eigen::Index i = 0; i < d.nonzero_columns(); ++i) w.value(d.singular_values[i]);
  w.end_array();
  w.key("threshold").value(d.threshold).key("relative_threshold").value(RankDecision::relative_threshold);
  // JSON has no infinity: an infinite gap (full rank, or an exact zero
  // singular value after the rank) is written as null.
  w.key("gap").value(d.gap).key("decisive").value(d.decisive());
}

void write_parameters(JsonWriter& w, const IdentifiabilityAnalysis& a) {
  w.key("parameters").begin_array();
  for (Eigen::Index c = 0; c < a.model_column_count(); ++c) {
    const Parameter& p = a.model.parameters[static_cast<std::size_t>(a.jacobian.parameter_of_column[static_cast<std::size_t>(c)])];
    w.begin_object().key("name").value(p.name);
    w.key("class").value(class_name(a.classification.class_of_column[static_cast<std::size_t>(c)]));
    const int g = a.classification.group_of_column[static_cast<std::size_t>(c)];
    w.key("group");
    if (g >= 0)
      w.value(g + 1);
    else
      w.null();
    w.key("role").value(role_name(p.role)).key("unit").value(p.motion.motion == Motion::Translation ? "m" : "rad");
    w.key("nominal").value(p.nominal).end_object();
  }
  w.end_array();
}

void write_relations(JsonWriter& w, const IdentifiabilityAnalysis& a) {
  w.key("relations").begin_array();
  for (const Relation& r : a.relations) {
    w.begin_object().key("parameter").value(a.column_name(r.pivot));
    w.key("group").value(a.classification.group_of_column[static_cast<std::size_t>(r.pivot)] + 1);
    w.key("terms").begin_array();
    for (const RelationTerm& t : r.terms)
      w.begin_object().key("parameter").value(a.column_name(t.column)).key("coefficient").value(t.coefficient).end_object();
    w.end_array();
    w.key("text").value(relation_text(r, a.jacobian.column_names)).end_object();
  }
  w.end_array();
}

}  // namespace

std::string analysis_report_json(const IdentifiabilityAnalysis& a) {
  JsonWriter w;
  w.begin_object();
  w.key("model").value(a.model.name).key("model_form").value(a.as_written ? "as-written" : "complete");
  w.key("chain").value(format_chain(a.model));
  w.key("measurement").value(measurement_name(a.measurement.kind));
  w.key("tool_point").begin_array().value(a.tool_point.x()).value(a.tool_point.y()).value(a.tool_point.z()).end_array();
  w.key("samples").value(static_cast<long>(a.jacobian.configurations.cols()));
  w.key("seed").value(static_cast<long>(a.seed));
  w.key("parameter_count").value(static_cast<long>(a.model_column_count()));
  w.key("rank").value(a.rank());
  if (a.jacobian.measuring_frame_columns > 0)
    w.key("measuring_frame").begin_object().key("parameters").value(a.jacobian.measuring_frame_columns)
        .key("rank").value(a.frame_rank).key("rank_with_frame").value(a.rank_with_frame).end_object();
  write_decision(w, a.decision);
  write_formula(w, a);
  write_parameters(w, a);
  w.key("groups").begin_array();
  for (std::size_t g = 0; g < a.classification.groups.size(); ++g) {
    w.begin_object().key("group").value(static_cast<int>(g) + 1).key("parameters").begin_array();
    for (Eigen::Index c : a.classification.groups[g]) w.value(a.column_name(c));
    w.end_array().end_object();
  }
  w.end_array();
  write_relations(w, a);
  w.key("warnings").value(a.warnings);
  w.end_object();
  return w.str() + "\n";
}

}  // namespace kinsynth
