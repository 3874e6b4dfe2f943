#include "analysis/relations.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

namespace kinsynth {
namespace {

constexpr double kZero = 1e-9;
// A pivot's row keeps at least this much norm outside the span of the pivots
// chosen before it: a genuine dependency's rows have parts of order one, a
// rounding residue has about 1e-14.
constexpr double kPivotPart = 1e-3;

// The part of v outside the span of the orthonormal columns of Q (twice
// projected, which keeps it accurate when the part is small).
Eigen::VectorXd outside(const Eigen::MatrixXd& Q, Eigen::VectorXd v) {
  for (int pass = 0; pass < 2; ++pass) v -= Q * (Q.transpose() * v);
  return v;
}

}  // namespace

bool in_identifiable_subspace(const RankDecision& d, Eigen::Index c) {
  const Eigen::Index nullity = d.nonzero_columns() - d.rank;
  return nullity <= 0 || d.V.row(c).segment(d.rank, nullity).norm() <= identifiable_null_row;
}

std::vector<Relation> quasi_diagonal_relations(const RankDecision& d) {
  const Eigen::Index p = d.V.rows();
  const Eigen::Index k = d.nonzero_columns();
  const Eigen::Index nullity = k - d.rank;
  if (nullity <= 0) return {};
  // N: the null directions of the scaled matrix (the non-zero columns' null
  // vectors occupy V's columns rank..k-1), one row per column.
  Eigen::MatrixXd N = d.V.middleCols(d.rank, nullity);
  for (Eigen::Index c = 0; c < p; ++c)
    if (in_identifiable_subspace(d, c)) N.row(c).setZero();

  // Pivots: from the last column, those whose rows add a well-resolved
  // direction to the span of the chosen ones.
  std::vector<Eigen::Index> pivots;
  Eigen::MatrixXd Q(nullity, 0);
  const auto take = [&](Eigen::Index c, const Eigen::VectorXd& part) {
    pivots.push_back(c);
    Q.conservativeResize(Eigen::NoChange, Q.cols() + 1);
    Q.col(Q.cols() - 1) = part.normalized();
  };
  for (Eigen::Index c = p - 1; c >= 0 && static_cast<Eigen::Index>(pivots.size()) < nullity; --c) {
    const Eigen::VectorXd part = outside(Q, N.row(c).transpose());
    if (part.norm() > kPivotPart) take(c, part);
  }
  while (static_cast<Eigen::Index>(pivots.size()) < nullity) {
    Eigen::Index best = -1;
    Eigen::VectorXd best_part;
    for (Eigen::Index c = 0; c < p; ++c) {
      if (std::find(pivots.begin(), pivots.end(), c) != pivots.end()) continue;
      const Eigen::VectorXd part = outside(Q, N.row(c).transpose());
      if (best < 0 || part.norm() > best_part.norm()) best = c, best_part = part;
    }
    if (best < 0 || best_part.norm() <= kZero) break;
    take(best, best_part);
  }
  const auto count = static_cast<Eigen::Index>(pivots.size());
  if (count == 0) return {};

  // Echelon rows: E = (N_P)^-1 N^T restricted to the directions the pivots
  // span, so E has the identity in the pivots' columns.
  Eigen::MatrixXd N_P(count, nullity);
  for (Eigen::Index i = 0; i < count; ++i) N_P.row(i) = N.row(pivots[static_cast<std::size_t>(i)]);
  // N_P's rows are independent (each kept a part outside the others' span),
  // so N_P X = I has a solution: the combinations of null directions whose
  // pivot entries are those of the identity.
  const Eigen::MatrixXd combination = N_P.fullPivLu().solve(Eigen::MatrixXd::Identity(count, count));
  const Eigen::MatrixXd E = (N * combination).transpose();  // count x p

  std::vector<Relation> out;
  for (Eigen::Index r = 0; r < count; ++r) {
    Relation rel;
    rel.pivot = pivots[static_cast<std::size_t>(r)];
    // Back to model units: the unscaled null vector is L = diag(scale) * row;
    // dividing by L_pivot makes the pivot's coefficient one.
    const double pivot_entry = d.column_scale[rel.pivot];
    for (Eigen::Index c = 0; c < p; ++c) {
      if (std::find(pivots.begin(), pivots.end(), c) != pivots.end() || std::abs(E(r, c)) < kZero) continue;
      rel.terms.push_back({c, -E(r, c) * d.column_scale[c] / pivot_entry});
    }
    out.push_back(std::move(rel));
  }
  // Ordered by pivot along the chain, which reads more naturally.
  std::sort(out.begin(), out.end(), [](const Relation& a, const Relation& b) { return a.pivot < b.pivot; });
  return out;
}

Eigen::VectorXd relation_vector(const Relation& relation, Eigen::Index columns) {
  Eigen::VectorXd l = Eigen::VectorXd::Zero(columns);
  l[relation.pivot] = 1.0;
  for (const RelationTerm& t : relation.terms) l[t.column] = -t.coefficient;
  return l;
}

std::string relation_text(const Relation& relation, const std::vector<std::string>& names) {
  std::string out = names[static_cast<std::size_t>(relation.pivot)] + " = ";
  for (std::size_t i = 0; i < relation.terms.size(); ++i) {
    const RelationTerm& t = relation.terms[i];
    const bool negative = t.coefficient < 0;
    if (i == 0)
      out += negative ? "-" : "";
    else
      out += negative ? " - " : " + ";
    const double magnitude = std::abs(t.coefficient);
    if (std::abs(magnitude - 1.0) > 1e-9) out += fmt::format("{:.6g}*", magnitude);
    out += names[static_cast<std::size_t>(t.column)];
  }
  if (relation.terms.empty()) out += "0";
  return out;
}

}  // namespace kinsynth
