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
  double smallest_kept = std::numeric_limits<double>::infinity();
  double largest_rejected = 0.0;
  for (int c : order) {
    const Eigen::Index col = c;
    const double norm = J.col(col).norm();
    if (!(norm > zero_column * largest)) continue;  // residual stays 0: no effect at all
    Eigen::VectorXd v = J.col(col) / norm;
    for (int pass = 0; pass < 2; ++pass)
      for (Eigen::Index b = 0; b < size; ++b) v -= basis.col(b).dot(v) * basis.col(b);
    const double r = v.norm();
    s.residual[static_cast<std::size_t>(c)] = r;
    if (r > tolerance) {
      basis.col(size++) = v / r;
      s.kept[static_cast<std::size_t>(c)] = true;
      smallest_kept = std::min(smallest_kept, r);
    } else {
      largest_rejected = std::max(largest_rejected, r);
    }
  }
  s.rank = static_cast<int>(size);
  s.separation = largest_rejected > 0.0 ? smallest_kept / largest_rejected
                                        : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace kinsynth
