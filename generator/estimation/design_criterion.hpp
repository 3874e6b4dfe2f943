// Scalar criteria of a measurement plan's information matrix M = J^T J
// (paper 6.2: cov = sigma^2 M^-1, eq. 28). Each is "larger is better".
//
// A plan's columns mix lengths and angles, so A and E would change with the
// units. The criteria are therefore taken on the scaled information
// S M S, S = diag(1 / s_c), where s_c is a reference size of column c (the
// RMS norm of its rows over a candidate set, per measurement): a parameter's
// variance is then counted relative to what one typical measurement tells
// of it. D is unaffected by S up to a constant.
#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace kinsynth {

enum class DesignCriterion {
  D,  // log det(S M S): the volume of the confidence ellipsoid, smaller (ref. 9 of the paper)
  A,  // -trace((S M S)^-1): the sum of the scaled parameter variances, smaller
  E,  // lambda_min(S M S): the worst direction's variance, smaller
};

// "d", "a", "e"; nullopt otherwise.
std::optional<DesignCriterion> parse_design_criterion(std::string_view name);
std::string_view design_criterion_name(DesignCriterion c);
// One line saying what the criterion measures, for reports and --help.
std::string_view design_criterion_meaning(DesignCriterion c);

// The criterion of an already scaled information matrix; -infinity when it
// is singular (not positive definite to working precision).
double design_criterion_value(DesignCriterion c, const Eigen::MatrixXd& scaled_information);

}  // namespace kinsynth
