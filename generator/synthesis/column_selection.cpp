#include "synthesis/column_selection.hpp"

#include <algorithm>
#include <limits>

namespace kinsynth {

ColumnSelection select_independent_columns(const Eigen::MatrixXd& J, const std::vector<int>& order,
                                           double tolerance, double zero_fraction) {
  ColumnSelection s;
  const auto columns = static_cast<std::size_t>(J.cols());
  s.kept.assign(columns, false);
  s.residual.assign(columns, 0.0);
  const double largest = J.cols() > 0 ? J.colwise().norm().maxCoeff() : 0.0;
  const double zero_column = zero_fraction;

  // Orthonormal basis of the kept columns, grown one column at a time
  // (modified Gram-Schmidt, applied twice: one pass loses orthogonality when
  // a column is nearly dependent, two passes are enough in practice).
  Eigen::MatrixXd basis(J.rows(), J.cols());
  Eigen::Index size = 0;
  std::vector<double> levels;
  for (const double level : selection_levels)
    if (level > tolerance) levels.push_back(level);
  levels.push_back(tolerance);
  for (const double level : levels) {
    for (int c : order) {
      const auto index = static_cast<std::size_t>(c);
      if (s.kept[index]) continue;
      const Eigen::Index col = c;
      const double norm = J.col(col).norm();
      if (!(norm > zero_column * largest)) continue;  // residual stays 0: no effect at all
      Eigen::VectorXd v = J.col(col) / norm;
      for (int pass = 0; pass < 2; ++pass)
        for (Eigen::Index b = 0; b < size; ++b) v -= basis.col(b).dot(v) * basis.col(b);
      const double r = v.norm();
      s.residual[index] = r;
      if (r > level) {
        basis.col(size++) = v / r;
        s.kept[index] = true;
      }
    }
  }
  double smallest_kept = std::numeric_limits<double>::infinity();
  double largest_rejected = 0.0;
  for (std::size_t c = 0; c < columns; ++c) {
    if (s.kept[c])
      smallest_kept = std::min(smallest_kept, s.residual[c]);
    else
      largest_rejected = std::max(largest_rejected, s.residual[c]);
  }
  s.rank = static_cast<int>(size);
  s.separation = largest_rejected > 0.0 ? smallest_kept / largest_rejected
                                        : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace kinsynth
