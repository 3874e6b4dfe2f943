// Prints the rank the runtime's rank rule gives a 6x3 matrix whose third
// column is the sum of the first two: 2.
#include <Eigen/SVD>
#include <iostream>

#include "kinsynth/runtime/rank_rule.hpp"

int main() {
  Eigen::Matrix<double, 6, 3> m;
  m.col(0) << 1, 0, 2, 0, 1, 0;
  m.col(1) << 0, 1, 0, 3, 0, 1;
  m.col(2) = m.col(0) + m.col(1);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 3>> svd(m);
  std::cout << "rank " << kinsynth::runtime::RankRule::rank(svd.singularValues(), 3) << "\n";
  return 0;
}
