// The whole identifiability analysis of one model under one measuring rig:
// the paper's algorithm of section 3 with the measurement functions of
// sections 5.4 and 5.5.
#pragma once

#include <string>
#include <vector>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/classification.hpp"
#include "analysis/closed_form.hpp"
#include "analysis/measurement.hpp"
#include "analysis/rank.hpp"
#include "analysis/relations.hpp"
#include "error/error.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct AnalysisOptions {
  SamplingOptions sampling;
  // false: analyse the complete model built from the given one (paper eq. 5);
  // true: analyse the given model's own free parameters.
  bool as_written = false;
};

struct IdentifiabilityAnalysis {
  Model model;  // the model analysed: the complete model unless as written
  bool as_written = false;
  MeasurementSpec measurement;
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();  // the point the rig observes, in the end frame
  std::uint64_t seed = 1;
  AggregatedJacobian jacobian;  // all columns, the measuring frame's last
  // Rank decision on the model's columns; for relative rigs after the
  // measuring frame's span is removed (see measuring_frame.hpp).
  RankDecision decision;
  int frame_rank = 0;       // relative rigs: rank of the measuring frame's columns
  int rank_with_frame = 0;  // relative rigs: rank of all columns
  std::vector<Relation> relations;  // columns index the model's columns
  Classification classification;
  ClosedForm formula;
  bool formula_agrees = false;
  std::string formula_note;           // why rank and formula differ, when they do
  std::vector<std::string> warnings;  // doubts about the decision

  int rank() const { return decision.rank; }
  Eigen::Index model_column_count() const { return jacobian.J.cols() - jacobian.measuring_frame_columns; }
  // J_a restricted to the model's columns (as sampled, before any elimination).
  Eigen::MatrixXd model_jacobian() const { return jacobian.J.leftCols(model_column_count()); }
  const std::string& column_name(Eigen::Index c) const { return jacobian.column_names[static_cast<std::size_t>(c)]; }
};

// Throws InputError (sampling errors) or ModelError (a complete
// model that cannot be built).
IdentifiabilityAnalysis analyze_identifiability(const Model& model, const MeasurementSpec& measurement,
                                                const AnalysisOptions& options = {});

}  // namespace kinsynth
