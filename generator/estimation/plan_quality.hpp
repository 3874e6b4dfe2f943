// What a measurement plan promises before it is run (paper 6.2): the rank of
// its identification Jacobian by the project's one rank rule, a design
// criterion, the condition number, and the predicted standard deviation of
// every estimated quantity, cov = sigma^2 (J^T J)^-1 (eq. 28). Works for
// every rig: the measuring frame's six columns of a relative rig are
// estimated alongside the model's.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/rank.hpp"
#include "estimation/design_criterion.hpp"

namespace kinsynth {

struct PlanQuality {
  Eigen::Index configurations = 0;
  RankDecision rank;                       // of J with unit-norm columns
  bool identifiable = false;               // rank == number of columns
  double criterion = 0;                    // design_criterion_value under the given scale
  double condition = 0;                    // sigma_1 / sigma_min of J with unit-norm columns; inf when rank-deficient
  Eigen::VectorXd sigma;                   // predicted std dev per column; empty when not identifiable
  std::vector<std::string> column_names;   // as in AggregatedJacobian
  std::vector<bool> column_is_length;      // for units in reports
};

PlanQuality assess_plan(const Model& model, const MeasurementSpec& measurement, const Eigen::MatrixXd& configurations,
                        DesignCriterion criterion, const Eigen::VectorXd& column_scale, double sigma);

// Which columns of an aggregated Jacobian are lengths (translations).
std::vector<bool> length_columns(const Model& model, const AggregatedJacobian& a);

}  // namespace kinsynth
