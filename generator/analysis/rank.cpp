#include "analysis/rank.hpp"

#include <limits>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "kinematics/resolution.hpp"

namespace kinsynth {

RankDecision decide_rank(const Eigen::MatrixXd& J) {
  return decide_rank(J, J.cols() > 0 ? J.colwise().norm().maxCoeff() : 0.0);
}

RankDecision decide_rank(const Eigen::MatrixXd& J, double reference_norm) {
  return decide_rank(J, reference_norm, RankDecision::zero_column_tolerance);
}

RankDecision decide_jacobian_rank(const Eigen::MatrixXd& J, double reference_norm) {
  if (reference_norm < 0.0) reference_norm = J.cols() > 0 ? J.colwise().norm().maxCoeff() : 0.0;
  return decide_rank(J, reference_norm, resolvable_fraction);
}

RankDecision decide_rank(const Eigen::MatrixXd& J, double reference_norm, double zero_fraction) {
  RankDecision d;
  const Eigen::Index p = J.cols();
  const Eigen::VectorXd norms = J.colwise().norm().transpose();
  const double largest = reference_norm;
  d.column_scale = Eigen::VectorXd::Zero(p);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index c = 0; c < p; ++c) {
    if (largest > 0.0 && norms[c] > zero_fraction * largest) {
      kept.push_back(c);
      d.column_scale[c] = 1.0 / norms[c];
    } else {
      d.zero_columns.push_back(c);
    }
  }
  const Eigen::Index k = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd scaled(J.rows(), k);
  for (Eigen::Index c = 0; c < k; ++c) scaled.col(c) = J.col(kept[static_cast<std::size_t>(c)]) * d.column_scale[kept[static_cast<std::size_t>(c)]];

  d.singular_values = Eigen::VectorXd::Zero(p);
  d.V = Eigen::MatrixXd::Zero(p, p);
  if (k > 0) {
    // For a tall J_a (thousands of rows, tens of columns) a Householder QR
    // first leaves the k x k factor R with the same singular values and right
    // singular vectors (J = QR, R = U S V^T gives J = (QU) S V^T); the SVD of
    // the small R is then cheap, and Jacobi's is accurate to full relative
    // precision on it.
    Eigen::MatrixXd small;
    if (scaled.rows() > 2 * k) {
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(scaled);
      small = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
    } else {
      small = scaled;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(small, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    d.singular_values.head(s.size()) = s;
    for (Eigen::Index c = 0; c < k; ++c) d.V.row(kept[static_cast<std::size_t>(c)]).head(k) = svd.matrixV().row(c);
  }
  for (std::size_t z = 0; z < d.zero_columns.size(); ++z) d.V(d.zero_columns[z], k + static_cast<Eigen::Index>(z)) = 1.0;

  d.threshold = k > 0 ? RankDecision::relative_threshold * d.singular_values[0] : 0.0;
  while (d.rank < k && d.singular_values[d.rank] > d.threshold) ++d.rank;
  // The gap is measured among the columns that entered the SVD: the zero
  // columns left out are exact zeros and decide nothing.
  if (d.rank == k)
    d.gap = std::numeric_limits<double>::infinity();
  else if (d.rank == 0)
    d.gap = 0.0;
  else
    d.gap = d.singular_values[d.rank] > 0.0 ? d.singular_values[d.rank - 1] / d.singular_values[d.rank]
                                            : std::numeric_limits<double>::infinity();
  return d;
}

}  // namespace kinsynth
