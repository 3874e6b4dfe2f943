// Statements 1-3 of the paper: each column of the aggregated Jacobian is an
// identifiable, non-identifiable or semi-identifiable parameter, and the
// semi-identifiable ones fall into groups.
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "analysis/rank.hpp"
#include "analysis/relations.hpp"

namespace kinsynth {

enum class ParameterClass { Identifiable, NonIdentifiable, SemiIdentifiable };

// "identifiable", "non-identifiable", "semi-identifiable"
std::string_view class_name(ParameterClass c);

struct Classification {
  std::vector<ParameterClass> class_of_column;
  // Group number (0-based) of each semi-identifiable column, -1 otherwise.
  std::vector<int> group_of_column;
  // Columns of each group in column order.
  std::vector<std::vector<Eigen::Index>> groups;
};

// Statement 2: a zero column is non-identifiable (left out before the SVD).
// Statement 1: a column whose row of the null basis [V_{r+1} .. V_p] is zero
// (in_identifiable_subspace, relations.hpp) is identifiable. The rest are semi-identifiable.
// Groups: two parameters share a group when some relation binds them, directly
// or through others. The groups are the connected components of the column
// dependencies, so they do not depend on which relations were chosen.
Classification classify_columns(const RankDecision& decision, const std::vector<Relation>& relations);

}  // namespace kinsynth
