#include "analysis/classification.hpp"

#include <numeric>

namespace kinsynth {
namespace {

// Union-find over columns.
Eigen::Index find_root(std::vector<Eigen::Index>& parent, Eigen::Index c) {
  while (parent[static_cast<std::size_t>(c)] != c) {
    parent[static_cast<std::size_t>(c)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(c)])];
    c = parent[static_cast<std::size_t>(c)];
  }
  return c;
}

}  // namespace

std::string_view class_name(ParameterClass c) {
  switch (c) {
    case ParameterClass::Identifiable: return "identifiable";
    case ParameterClass::NonIdentifiable: return "non-identifiable";
    case ParameterClass::SemiIdentifiable: return "semi-identifiable";
  }
  return "?";
}

Classification classify_columns(const RankDecision& d, const std::vector<Relation>& relations) {
  const Eigen::Index p = d.V.rows();
  Classification out;
  out.class_of_column.assign(static_cast<std::size_t>(p), ParameterClass::Identifiable);
  out.group_of_column.assign(static_cast<std::size_t>(p), -1);
  for (Eigen::Index c = 0; c < p; ++c)
    if (!in_identifiable_subspace(d, c))
      out.class_of_column[static_cast<std::size_t>(c)] = ParameterClass::SemiIdentifiable;
  for (Eigen::Index z : d.zero_columns) out.class_of_column[static_cast<std::size_t>(z)] = ParameterClass::NonIdentifiable;

  std::vector<Eigen::Index> parent(static_cast<std::size_t>(p));
  std::iota(parent.begin(), parent.end(), Eigen::Index{0});
  for (const Relation& r : relations)
    for (const RelationTerm& t : r.terms) parent[static_cast<std::size_t>(find_root(parent, t.column))] = find_root(parent, r.pivot);
  std::vector<int> group_of_root(static_cast<std::size_t>(p), -1);
  for (Eigen::Index c = 0; c < p; ++c) {
    if (out.class_of_column[static_cast<std::size_t>(c)] != ParameterClass::SemiIdentifiable) continue;
    int& g = group_of_root[static_cast<std::size_t>(find_root(parent, c))];
    if (g < 0) {
      g = static_cast<int>(out.groups.size());
      out.groups.emplace_back();
    }
    out.group_of_column[static_cast<std::size_t>(c)] = g;
    out.groups[static_cast<std::size_t>(g)].push_back(c);
  }
  return out;
}

}  // namespace kinsynth
