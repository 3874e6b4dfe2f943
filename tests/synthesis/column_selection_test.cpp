// Greedy independent-column selection on matrices whose dependencies are
// known by construction.
#include <doctest/doctest.h>

#include "synthesis/column_selection.hpp"

using namespace kinsynth;

namespace {

// Columns a, b, a + b, 1000 a, c, 0 of random a, b, c: the dependencies are
// exact by construction.
Eigen::MatrixXd known_dependencies() {
  const Eigen::MatrixXd abc = Eigen::MatrixXd::Random(12, 3);
  Eigen::MatrixXd J(12, 6);
  J.col(0) = abc.col(0);
  J.col(1) = abc.col(1);
  J.col(2) = abc.col(0) + abc.col(1);
  J.col(3) = 1000.0 * abc.col(0);
  J.col(4) = abc.col(2);
  J.col(5).setZero();
  return J;
}

}  // namespace

TEST_CASE("columns are kept in the given order when they raise the rank") {
  const Eigen::MatrixXd J = known_dependencies();
  const ColumnSelection left = select_independent_columns(J, {0, 1, 2, 3, 4, 5});
  CHECK(left.kept == std::vector<bool>{true, true, false, false, true, false});
  CHECK(left.rank == 3);
  const ColumnSelection right = select_independent_columns(J, {5, 4, 3, 2, 1, 0});
  CHECK(right.kept == std::vector<bool>{false, false, true, true, true, false});
  CHECK(right.rank == 3);
}

TEST_CASE("the decision does not depend on column scale") {
  // Column 3 is 1000 x column 0 (a length in mm against one in m); scaling
  // must not let it pass as independent, nor a small column be lost.
  Eigen::MatrixXd J = known_dependencies();
  J.col(4) *= 1e-6;
  const ColumnSelection s = select_independent_columns(J, {3, 0, 4, 1, 2, 5});
  CHECK(s.kept == std::vector<bool>{false, true, false, true, true, false});
  // Exact dependencies leave rounding-level residuals, independent columns
  // order-one ones: the separation spans many orders of magnitude.
  CHECK(s.separation > 1e8);
}

TEST_CASE("a column adding only a sliver of a new direction waits for one that adds it clearly") {
  // Columns a, a + 3e-8 b (a rotation about an axis 3e-8 rad off a joint's),
  // b, c: {a, b, c} and {a, sliver, c} span the same space, but with the
  // sliver the parameter of b's direction is 1 / 3e-8 times less certain.
  const Eigen::MatrixXd abc = Eigen::MatrixXd::Random(12, 3);
  Eigen::MatrixXd J(12, 4);
  J.col(0) = abc.col(0);
  J.col(1) = abc.col(0) + 3e-8 * abc.col(1).norm() / abc.col(0).norm() * abc.col(1);
  J.col(2) = abc.col(1);
  J.col(3) = abc.col(2);
  const ColumnSelection s = select_independent_columns(J, {0, 1, 2, 3});
  CHECK(s.kept == std::vector<bool>{true, false, true, true});
  CHECK(s.rank == 3);
  // The sliver, measured against everything kept, is a rounding residue.
  CHECK(s.residual[1] < 1e-12);
  CHECK(s.separation > 1e8);
  // A sliver that is the only carrier of its direction is still kept, at the
  // last threshold: the rank does not drop.
  const Eigen::MatrixXd without_b = J(Eigen::all, std::vector<int>{0, 1, 3});
  const ColumnSelection only = select_independent_columns(without_b, {0, 1, 2});
  CHECK(only.kept == std::vector<bool>{true, true, true});
  CHECK(only.residual[1] == doctest::Approx(3e-8).epsilon(0.2));
}
