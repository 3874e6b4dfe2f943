#include "report/analysis_text.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/notation.hpp"

namespace kinsynth {
namespace {

std::string rig_description(const IdentifiabilityAnalysis& a) {
  const Eigen::Vector3d& t = a.tool_point;
  const std::string point = fmt::format("({:.6g}, {:.6g}, {:.6g}) m in the end frame", t.x(), t.y(), t.z());
  switch (a.measurement.kind) {
    case MeasurementKind::Pose: return "full pose (position of " + point + " and orientation of the end frame)";
    case MeasurementKind::Position: return "position of the tool point " + point;
    case MeasurementKind::RelativePose:
      return "full pose of the tool point " + point + ", relative to a measuring frame of unknown placement";
    case MeasurementKind::RelativePosition:
      return "position of the tool point " + point + ", relative to a measuring frame of unknown placement";
  }
  return "?";
}

std::string names_of(const IdentifiabilityAnalysis& a, ParameterClass wanted) {
  std::string out;
  int count = 0;
  for (Eigen::Index c = 0; c < a.model_column_count(); ++c) {
    if (a.classification.class_of_column[static_cast<std::size_t>(c)] != wanted) continue;
    out += (count++ % 12 == 0 ? "\n    " : " ") + a.column_name(c);
  }
  return fmt::format("{} ({}):{}\n", class_name(wanted), count, count == 0 ? " none" : out);
}

std::string singular_value_lines(const RankDecision& d) {
  std::string out;
  const Eigen::Index k = d.nonzero_columns();
  for (Eigen::Index i = 0; i < k; ++i) {
    if (i % 8 == 0) out += fmt::format("\n  {:>3}: ", i + 1);
    out += fmt::format(" {:10.4g}{}", d.singular_values[i], i + 1 == d.rank && i + 1 < k ? " |" : "");
  }
  return out + "\n";
}

}  // namespace

std::string rank_evidence_text(const RankDecision& d) {
  std::string out = fmt::format("rank decision: columns scaled to unit norm");
  if (!d.zero_columns.empty()) out += fmt::format(", {} zero columns left out", d.zero_columns.size());
  out += fmt::format("; threshold {:g} x sigma_1 = {:.3g}", RankDecision::relative_threshold, d.threshold);
  if (d.rank < d.nonzero_columns()) {
    out += fmt::format("; sigma_{} = {:.4g}, sigma_{} = {:.3g}, gap {}", d.rank, d.singular_values[d.rank - 1],
                       d.rank + 1, d.singular_values[d.rank],
                       std::isinf(d.gap) ? std::string("infinite (exact zero)") : fmt::format("{:.3g}", d.gap));
    out += d.decisive() ? fmt::format(" (decisive: >= {:g})", RankDecision::decisive_gap)
                        : fmt::format(" (NOT decisive: < {:g})", RankDecision::decisive_gap);
  } else if (d.rank > 0) {
    out += fmt::format("; full column rank, smallest sigma_{} = {:.4g}", d.rank, d.singular_values[d.rank - 1]);
  }
  return out + "\n";
}

std::string closed_form_text(const IdentifiabilityAnalysis& a) {
  const ClosedForm& f = a.formula;
  std::string vars = fmt::format("r = {}, p = {}", f.revolute, f.prismatic);
  if (observed_quantity(a.measurement.kind) == Measurement::Position) {
    vars += fmt::format(", s = {}", f.singular);
    if (f.singular > 0) {
      std::string joints;
      for (const std::string& j : f.singular_joints) joints += (joints.empty() ? "" : ", ") + j;
      vars += " (axes of " + joints + " pass through the tool point)";
    }
  }
  std::string out = fmt::format("closed form: {} = {} ({}) = {} with {}{}\n", f.name, f.expression, f.source, f.value,
                                vars, a.as_written ? ", for a complete model of this arm" : "");
  out += a.formula_agrees ? fmt::format("  rank {} agrees with the closed form\n", a.rank())
                          : fmt::format("  rank {} differs from the closed form {}: {}\n", a.rank(), f.value, a.formula_note);
  return out;
}

namespace {

std::string groups_text(const IdentifiabilityAnalysis& a) {
  const Classification& cl = a.classification;
  std::string out;
  std::vector<bool> is_pivot(static_cast<std::size_t>(a.model_column_count()), false);
  for (const Relation& r : a.relations) is_pivot[static_cast<std::size_t>(r.pivot)] = true;
  for (std::size_t g = 0; g < cl.groups.size(); ++g) {
    std::string members, independent;
    for (Eigen::Index c : cl.groups[g]) {
      members += (members.empty() ? "" : " ") + a.column_name(c);
      if (!is_pivot[static_cast<std::size_t>(c)]) independent += (independent.empty() ? "" : " ") + a.column_name(c);
    }
    std::string relations;
    int count = 0;
    for (const Relation& r : a.relations) {
      if (cl.group_of_column[static_cast<std::size_t>(r.pivot)] != static_cast<int>(g)) continue;
      relations += "      " + relation_text(r, a.jacobian.column_names) + "\n";
      ++count;
    }
    out += fmt::format("  group {} {{{}}}: {} relation{}; independent: {}\n{}", g + 1, members, count,
                       count == 1 ? "" : "s", independent.empty() ? "none" : independent, relations);
  }
  return out;
}

}  // namespace

std::string analysis_report_text(const IdentifiabilityAnalysis& a) {
  const Eigen::Index columns = a.model_column_count();
  std::string out = fmt::format("== Identifiability of {}, {}: {} parameters\n", a.model.name.empty() ? "the model" : a.model.name,
                                a.as_written ? "the model as written" : "complete model (paper eq. 5)", columns);
  out += "T = " + format_chain(a.model) + "\n";
  out += "measured: " + rig_description(a) + "\n";
  out += fmt::format("J_a: {} random configurations within the joint limits (seed {}), {} x {}\n",
                     a.jacobian.configurations.cols(), a.seed, a.jacobian.J.rows(), a.jacobian.J.cols());
  if (a.jacobian.measuring_frame_columns > 0)
    out += fmt::format(
        "measuring frame: its placement adds {} unknown parameters (M.Tx .. M.Rz, rank {}); rank of all {} columns "
        "{}, of the manipulator {} - {} = {} (its columns taken modulo the measuring frame's)\n",
        a.jacobian.measuring_frame_columns, a.frame_rank, a.jacobian.J.cols(), a.rank_with_frame, a.rank_with_frame,
        a.frame_rank, a.rank_with_frame - a.frame_rank);
  out += fmt::format("\nrank: {} of {} parameters identifiable\n", a.rank(), columns);
  out += closed_form_text(a);
  out += rank_evidence_text(a.decision);
  out += "singular values of the scaled columns (| marks the rank):" + singular_value_lines(a.decision);
  for (const std::string& w : a.warnings) out += "warning: " + w + "\n";
  out += "\n" + names_of(a, ParameterClass::Identifiable) + names_of(a, ParameterClass::NonIdentifiable);
  const auto& groups = a.classification.groups;
  std::size_t semi = 0;
  for (const auto& g : groups) semi += g.size();
  out += fmt::format("semi-identifiable ({}) in {} group{}{}\n", semi, groups.size(), groups.size() == 1 ? "" : "s",
                     groups.empty() ? "" : ", each with its relations in quasi-diagonal form:");
  out += groups_text(a);
  if (!a.relations.empty())
    out += "A relation 'a = c*b + ...' says a unit change of a moves every measurement exactly as c units of b and "
           "the rest do (c in the model's units, e.g. m per rad); a is redundant given the others.\n";
  return out;
}

}  // namespace kinsynth
