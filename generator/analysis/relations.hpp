// Statement 3: the linear relations binding semi-identifiable parameters, in
// the simplified (quasi-diagonal) form "one parameter = combination of others".
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/rank.hpp"

namespace kinsynth {

struct RelationTerm {
  Eigen::Index column = 0;
  double coefficient = 0.0;  // in the model's units: (unit of the term) per (unit of the pivot)
};

// column(pivot) = sum of coefficient x column(term) over the terms: a unit
// change of the pivot parameter moves every measurement exactly as the
// combination does, so the pivot is redundant given the terms. The relation
// vector L (L_pivot = 1, L_term = -coefficient) satisfies J L = 0.
struct Relation {
  Eigen::Index pivot = 0;
  std::vector<RelationTerm> terms;
};

// One relation per null direction of the non-zero columns (their count is
// nonzero_columns() - rank). The null basis [V_{r+1} .. V_p] is brought to
// reduced row echelon form, eliminating from the last column towards the
// first with partial pivoting, so each relation expresses a parameter late in
// the chain by earlier ones and no pivot appears in another relation.
// Elimination works on the unit-norm columns, where entries are
// dimensionless; entries below 1e-9 there count as zero.
std::vector<Relation> quasi_diagonal_relations(const RankDecision& decision);

// The relation vector L in the model's units, one entry per column.
Eigen::VectorXd relation_vector(const Relation& relation, Eigen::Index columns);

// "dq2 = Rz0 - 0.25*Ty1", coefficients to six significant digits.
std::string relation_text(const Relation& relation, const std::vector<std::string>& column_names);

}  // namespace kinsynth
