#include "report/analysis_html.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/notation.hpp"
#include "report/analysis_json.hpp"
#include "report/analysis_text.hpp"

namespace kinsynth {
namespace {

// Index, singular value, threshold; the rank and the threshold are drawn from
// the data, so the script needs no numbers. Exact zeros (zero columns, or an
// exact dependency) have no place on a log scale and are left out of the plot.
ReportFigure singular_value_figure(const RankDecision& d) {
  std::string data;
  int zeros = 0;  // the zero columns' entries and exact dependencies
  for (Eigen::Index k = 0; k < d.singular_values.size(); ++k) {
    const double s = d.singular_values[k];
    if (!(s > 0)) {
      ++zeros;
      continue;
    }
    data += fmt::format("{} {} {} {}\n", k + 1, report_number(s), report_number(d.threshold), k < d.rank ? 1 : 0);
  }
  std::string caption = fmt::format(
      "Singular values of the aggregated Jacobian with unit-norm columns, log scale. A value counts towards the rank "
      "above the threshold {:g} x sigma_1 = {}; rank {}.",
      RankDecision::relative_threshold, report_number(d.threshold), d.rank);
  if (d.rank < d.nonzero_columns())
    caption += fmt::format(" Gap sigma_{} / sigma_{} = {}.", d.rank, d.rank + 1,
                           std::isinf(d.gap) ? std::string("infinite") : report_number(d.gap));
  if (zeros > 0) caption += fmt::format(" {} exact zero{}, which a log scale cannot show, not drawn.", zeros, zeros == 1 ? "" : "s");
  return {"singular_values", caption, data,
          "set logscale y\nset format y '10^{%L}'\nset grid\nset key bottom left\nset xlabel 'index'\n"
          "set ylabel 'singular value (scaled columns)'\n"
          "plot 'singular_values.dat' using 1:($4 > 0 ? $2 : 1/0) with points pt 7 title 'counted (rank)', "
          "'' using 1:($4 > 0 ? 1/0 : $2) with points pt 6 ps 1.3 title 'below the threshold', "
          "'' using 1:3 with lines dashtype 2 lw 2 title 'rank threshold'\n"};
}

ReportTable class_counts(const IdentifiabilityAnalysis& a) {
  ReportTable t{{"class", "parameters", "names"}, {}};
  for (ParameterClass c : {ParameterClass::Identifiable, ParameterClass::NonIdentifiable, ParameterClass::SemiIdentifiable}) {
    std::string names;
    int count = 0;
    for (Eigen::Index k = 0; k < a.model_column_count(); ++k) {
      if (a.classification.class_of_column[static_cast<std::size_t>(k)] != c) continue;
      names += (count++ == 0 ? "" : " ") + a.column_name(k);
    }
    t.rows.push_back({std::string(class_name(c)), std::to_string(count), count == 0 ? "none" : names});
  }
  return t;
}

ReportTable parameter_table(const IdentifiabilityAnalysis& a) {
  ReportTable t{{"parameter", "class", "group", "nominal", "unit"}, {}};
  for (Eigen::Index c = 0; c < a.model_column_count(); ++c) {
    const auto k = static_cast<std::size_t>(c);
    const Parameter& p = a.model.parameters[static_cast<std::size_t>(a.jacobian.parameter_of_column[k])];
    const int g = a.classification.group_of_column[k];
    t.rows.push_back({a.column_name(c), std::string(class_name(a.classification.class_of_column[k])),
                      g >= 0 ? std::to_string(g + 1) : "-", report_number(p.nominal),
                      p.motion.motion == Motion::Translation ? "m" : "rad"});
  }
  return t;
}

ReportTable relation_table(const IdentifiabilityAnalysis& a) {
  ReportTable t{{"group", "members", "relation"}, {}};
  for (const Relation& r : a.relations) {
    const int g = a.classification.group_of_column[static_cast<std::size_t>(r.pivot)];
    std::string members;
    if (g >= 0)  // a relation whose parameter is in no group is shown as such rather than dropped
      for (Eigen::Index c : a.classification.groups[static_cast<std::size_t>(g)])
        members += (members.empty() ? "" : " ") + a.column_name(c);
    t.rows.push_back({g >= 0 ? std::to_string(g + 1) : "-", g >= 0 ? members : "-", relation_text(r, a.jacobian.column_names)});
  }
  return t;
}

}  // namespace

HtmlReport analysis_html_report(const IdentifiabilityAnalysis& a, std::string title) {
  HtmlReport r(std::move(title));
  r.paragraph(fmt::format("{} of {}, {} measured: {} random configurations within the joint limits (seed {}), "
                          "J_a {} x {}. T = {}",
                          a.as_written ? "The model as written" : "The complete model (paper eq. 5)",
                          a.model.name.empty() ? std::string("the model") : a.model.name,
                          measurement_name(a.measurement.kind), a.jacobian.configurations.cols(), a.seed,
                          a.jacobian.J.rows(), a.jacobian.J.cols(), format_chain(a.model)));
  r.heading(fmt::format("Rank: {} of {} parameters identifiable", a.rank(), a.model_column_count()));
  if (a.jacobian.measuring_frame_columns > 0)
    r.paragraph(fmt::format("The measuring frame's placement adds {} unknown parameters (rank {}); the rank of all {} "
                            "columns is {}, of the manipulator {} - {} = {}.",
                            a.jacobian.measuring_frame_columns, a.frame_rank, a.jacobian.J.cols(), a.rank_with_frame,
                            a.rank_with_frame, a.frame_rank, a.rank_with_frame - a.frame_rank));
  r.paragraph(closed_form_text(a));
  r.paragraph(rank_evidence_text(a.decision));
  for (const std::string& w : a.warnings) r.paragraph("warning: " + w);
  r.figure(singular_value_figure(a.decision));
  r.heading("Classification");
  r.table(class_counts(a));
  r.table(parameter_table(a));
  const std::size_t groups = a.classification.groups.size();
  r.heading(fmt::format("Semi-identifiable groups and their relations ({} group{})", groups, groups == 1 ? "" : "s"));
  if (a.relations.empty()) {
    r.paragraph("No relations: every parameter is identifiable or non-identifiable.");
  } else {
    r.paragraph("A relation 'a = c*b + ...' says a unit change of a moves every measurement exactly as c units of b "
                "and the rest do (c in the model's units, e.g. m per rad); a is redundant given the others.");
    r.table(relation_table(a));
  }
  r.use_json(analysis_report_json(a));
  return r;
}

}  // namespace kinsynth
