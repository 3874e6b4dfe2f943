#include "analysis/relations.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace kinsynth {
namespace {

constexpr double kZero = 1e-9;

}  // namespace

std::vector<Relation> quasi_diagonal_relations(const RankDecision& d) {
  const Eigen::Index p = d.V.rows();
  const Eigen::Index k = d.nonzero_columns();
  const Eigen::Index nullity = k - d.rank;
  if (nullity <= 0) return {};
  // Rows: null directions of the scaled matrix (restricted to the non-zero
  // columns, whose null vectors occupy V's columns rank..k-1).
  Eigen::MatrixXd rows = d.V.middleCols(d.rank, nullity).transpose();
  std::vector<Eigen::Index> pivot_of_row(static_cast<std::size_t>(nullity), -1);
  Eigen::Index assigned = 0;
  for (Eigen::Index c = p - 1; c >= 0 && assigned < nullity; --c) {
    Eigen::Index best = -1;
    double best_value = kZero;
    for (Eigen::Index r = assigned; r < nullity; ++r)
      if (std::abs(rows(r, c)) > best_value) best = r, best_value = std::abs(rows(r, c));
    if (best < 0) continue;
    rows.row(best).swap(rows.row(assigned));
    rows.row(assigned) /= rows(assigned, c);
    for (Eigen::Index r = 0; r < nullity; ++r)
      if (r != assigned) rows.row(r) -= rows(r, c) * rows.row(assigned);
    pivot_of_row[static_cast<std::size_t>(assigned)] = c;
    ++assigned;
  }
  std::vector<Relation> out;
  for (Eigen::Index r = 0; r < assigned; ++r) {
    Relation rel;
    rel.pivot = pivot_of_row[static_cast<std::size_t>(r)];
    // Back to model units: the unscaled null vector is L = diag(scale) * row;
    // dividing by L_pivot makes the pivot's coefficient one.
    const double pivot_entry = d.column_scale[rel.pivot];
    for (Eigen::Index c = 0; c < p; ++c) {
      if (c == rel.pivot || std::abs(rows(r, c)) < kZero) continue;
      rel.terms.push_back({c, -rows(r, c) * d.column_scale[c] / pivot_entry});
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
