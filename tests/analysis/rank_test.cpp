// The rank decision against matrices of known rank built by construction.
#include <doctest/doctest.h>

#include <random>

#include "analysis/rank.hpp"

using namespace kinsynth;

namespace {

Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

}  // namespace

TEST_CASE("a product of a 300x5 and a 5x9 matrix has rank 5, whatever the column units") {
  std::mt19937 rng(3);
  Eigen::MatrixXd J = random_matrix(rng, 300, 5) * random_matrix(rng, 5, 9);
  const RankDecision d = decide_rank(J);
  CHECK(d.rank == 5);
  // A genuinely rank-5 product leaves the other singular values at rounding
  // level, so the gap is many orders above the 1e4 that counts as decisive.
  CHECK(d.gap > 1e10);
  CHECK(d.decisive());
  CHECK(d.threshold == doctest::Approx(RankDecision::relative_threshold * d.singular_values[0]));

  // Millimetres instead of metres in some columns, radians scaled in others:
  // the decision and the singular values of the scaled matrix do not change.
  Eigen::VectorXd units(9);
  units << 1000, 1, 1, 1e-3, 1, 1000, 1, 57.3, 1;
  const RankDecision scaled = decide_rank(J * units.asDiagonal());
  CHECK(scaled.rank == 5);
  CHECK((scaled.singular_values - d.singular_values).cwiseAbs().maxCoeff() < 1e-9);
  // Null vectors of the scaled matrix are null vectors of J once rescaled.
  const Eigen::MatrixXd null = d.V.rightCols(4);
  CHECK((J * d.column_scale.asDiagonal() * null).norm() < 1e-9);
}

TEST_CASE("zero columns are left out and reported; full rank has an infinite gap") {
  std::mt19937 rng(4);
  Eigen::MatrixXd J = random_matrix(rng, 50, 6);
  J.col(2).setZero();
  J.col(4) *= 1e-12;  // rounding-level residue of a column that should be zero
  const RankDecision d = decide_rank(J);
  CHECK(d.zero_columns == std::vector<Eigen::Index>{2, 4});
  CHECK(d.rank == 4);
  CHECK(d.nonzero_columns() == 4);
  CHECK(std::isinf(d.gap));
  CHECK(d.singular_values.size() == 6);
  CHECK(d.singular_values[4] == 0.0);
  CHECK(d.singular_values[5] == 0.0);
  // The zero columns' unit vectors come last in V.
  CHECK(d.V(2, 4) == 1.0);
  CHECK(d.V(4, 5) == 1.0);
  CHECK(d.column_scale[2] == 0.0);
}

TEST_CASE("a weak but genuine dependency is kept apart from an exact one") {
  std::mt19937 rng(9);
  Eigen::MatrixXd J = random_matrix(rng, 200, 4);
  // Column 3 nearly equals column 0: a real, weakly identifiable direction
  // of relative size 1e-6 stays above the 1e-10 threshold.
  J.col(3) = J.col(0) + 1e-6 * random_matrix(rng, 200, 1);
  const RankDecision d = decide_rank(J);
  CHECK(d.rank == 4);
  J.col(3) = J.col(0) - 2.0 * J.col(1);
  const RankDecision exact = decide_rank(J);
  CHECK(exact.rank == 3);
  CHECK(exact.gap > 1e10);
}
