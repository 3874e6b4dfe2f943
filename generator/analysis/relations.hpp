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

// Statement 1's test: a column whose row of the null basis
// [V_{r+1} .. V_p] has norm below this is identifiable (the basis is
// orthonormal, so members of a dependency have entries of order one; exact
// zeros come out at the rounding level, about 1e-14 of that).
inline constexpr double identifiable_null_row = 1e-8;

// Whether column c lies outside every null direction by that test (a zero
// column does too, but it is non-identifiable; see classification.hpp).
bool in_identifiable_subspace(const RankDecision& decision, Eigen::Index column);

// One relation per null direction of the non-zero columns (their count is
// nonzero_columns() - rank), in reduced row echelon form of the null basis:
// each relation expresses a parameter late in the chain (its pivot) by
// earlier ones, and no pivot appears in another relation. Pivots are chosen
// from the last column towards the first, a column being taken when its row
// of the null basis keeps a part of norm above 1e-3 outside the span of the
// pivots already chosen (so the pivots' block is well conditioned and no
// rounding residue becomes a pivot); directions left over take the columns
// with the largest such part. The rows of identifiable columns are zero
// before the elimination, so they appear in no relation. Elimination works
// on the unit-norm columns, where entries are dimensionless; entries below
// 1e-9 there count as zero.
std::vector<Relation> quasi_diagonal_relations(const RankDecision& decision);

// The relation vector L in the model's units, one entry per column.
Eigen::VectorXd relation_vector(const Relation& relation, Eigen::Index columns);

// "dq2 = Rz0 - 0.25*Ty1", coefficients to six significant digits.
std::string relation_text(const Relation& relation, const std::vector<std::string>& column_names);

}  // namespace kinsynth
