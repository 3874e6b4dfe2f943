#include "analysis/identifiability.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "analysis/complete_model.hpp"
#include "analysis/measuring_frame.hpp"
#include "kinematics/resolution.hpp"

namespace kinsynth {
namespace {

// Configurations on which s is decided: a handful is enough to tell an axis
// that always meets the tool point from one that meets it by accident.
constexpr Eigen::Index kGeometryConfigurations = 8;

std::string explain_formula_difference(const IdentifiabilityAnalysis& a) {
  const int rank = a.rank();
  const int formula = a.formula.value;
  const Eigen::Index columns = a.model_column_count();
  if (rank < formula && a.as_written) {
    std::string note = fmt::format(
        "the model as written identifies {} parameters where a complete model of this arm identifies {} ({} = {}): "
        "it cannot describe every deviation of the geometry, so it is not complete",
        rank, formula, a.formula.name, a.formula.expression);
    if (rank < columns) note += fmt::format("; besides, {} of its {} free parameters are redundant", columns - rank, columns);
    return note;
  }
  if (rank < formula)
    return fmt::format(
        "the rank is {} below the closed form, which holds for geometry in general position apart from the s "
        "trailing revolute axes through the tool point; this arm has further special geometry (axes or points "
        "that coincide at every sampled configuration){}, which the relations below show",
        formula - rank, a.decision.decisive() ? "" : " or the sampling leaves the decision in doubt");
  if (a.frame_rank < a.jacobian.measuring_frame_columns)
    return fmt::format("the closed form assumes that the measured points fix the measuring frame, but its {} "
                       "parameters have rank {} only here (the tool points lie on a line): the formula does not "
                       "apply, the rank is the count to trust",
                       a.jacobian.measuring_frame_columns, a.frame_rank);
  if (a.as_written)
    return fmt::format("the rank exceeds the closed form by {}: the closed form counts what a complete model of "
                       "this arm identifies, so the model or the formula's assumptions do not fit this arm",
                       rank - formula);
  return fmt::format(
      "the rank exceeds the closed form by {}: the formula takes each of the s = {} trailing revolute axes through "
      "the tool point to cost two parameters, which holds for one such axis at the end of the chain; when several "
      "axes meet the tool point the loss is not 2s, and the rank is the count to trust",
      rank - formula, a.formula.singular);
}

}  // namespace

IdentifiabilityAnalysis analyze_identifiability(const Model& model, const MeasurementSpec& measurement,
                                                const AnalysisOptions& options) {
  IdentifiabilityAnalysis a;
  a.as_written = options.as_written;
  a.model = options.as_written ? model : complete_model(model);
  a.measurement = measurement;
  a.tool_point = measurement.tool_point.value_or(a.model.tool_point_or_origin());
  if (observed_quantity(measurement.kind) == Measurement::Position) {
    const ToolPointOnAxis snap = snap_to_last_axis(a.model, a.tool_point);
    if (snap.moved > 0.0) {
      a.tool_point = snap.point;
      a.measurement.tool_point = snap.point;
      a.warnings.push_back(fmt::format(
          "the tool point is {:.3g} m from the axis of {}: closer than the data can resolve (below {:.3g} m, 1e-6 of "
          "the arm's size), so it is taken to be on the axis (moved onto it by {:.3g} m)",
          snap.moved, snap.joint, snap.tolerance, snap.moved));
    }
  }
  a.seed = options.sampling.seed;
  a.jacobian = aggregated_jacobian(a.model, a.measurement, options.sampling);

  if (a.jacobian.measuring_frame_columns > 0) {
    const FrameElimination e = eliminate_measuring_frame(a.jacobian.J, a.jacobian.measuring_frame_columns);
    a.decision = decide_jacobian_rank(e.model_columns, e.reference_norm);
    a.frame_rank = e.frame_rank;
    a.rank_with_frame = e.rank_with_frame;
    if (a.frame_rank != a.jacobian.measuring_frame_columns)
      a.warnings.push_back(fmt::format("the measuring frame's {} parameters have rank {} only: the sampled tool "
                                       "points do not fix the frame",
                                       a.jacobian.measuring_frame_columns, a.frame_rank));
    if (a.decision.rank != a.rank_with_frame - a.frame_rank)
      a.warnings.push_back(fmt::format("rank of the manipulator's part ({}) differs from rank of all columns minus "
                                       "rank of the measuring frame's ({} - {}): the decision is in doubt",
                                       a.decision.rank, a.rank_with_frame, a.frame_rank));
  } else {
    a.decision = decide_jacobian_rank(a.jacobian.J);
  }
  if (!a.decision.decisive())
    a.warnings.push_back(fmt::format("the singular-value gap sigma_{}/sigma_{} = {:.3g} is below {:g}: the rank "
                                     "decision is in doubt (try more samples or wider joint limits)",
                                     a.decision.rank, a.decision.rank + 1, a.decision.gap, RankDecision::decisive_gap));
  a.relations = quasi_diagonal_relations(a.decision);
  a.classification = classify_columns(a.decision, a.relations);

  const Eigen::Index geometry_samples = std::min(kGeometryConfigurations, a.jacobian.configurations.cols());
  a.formula = closed_form(a.model, a.measurement.kind, a.tool_point, a.jacobian.configurations.leftCols(geometry_samples));
  // A tool point off an axis by less than the data resolve is taken to be on
  // it (kinematics/resolution.hpp); say so unless it is on it to rounding.
  for (std::size_t i = 0; i < a.formula.singular_joints.size(); ++i) {
    const double d = a.formula.singular_distances[i];
    if (d > resolvable_fraction * a.formula.on_axis_tolerance)
      a.warnings.push_back(fmt::format(
          "the tool point is {:.3g} m from the axis of {}: closer than the data can resolve (below {:.3g} m, "
          "1e-6 of the arm's size), so it counts as on the axis (s) and the columns it barely moves count as zero",
          d, a.formula.singular_joints[i], a.formula.on_axis_tolerance));
  }
  a.formula_agrees = a.formula.value == a.rank();
  if (!a.formula_agrees) a.formula_note = explain_formula_difference(a);
  return a;
}

}  // namespace kinsynth
