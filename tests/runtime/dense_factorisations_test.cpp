// The runtime's own small dense factorisations against Eigen's (a second,
// independent implementation): the Jacobi-scaled Cholesky of the normal
// equations, the one-sided Jacobi SVD of the rank rule, and the choice
// between the covariance from the normal equations and from J_a itself;
// and the fold of J^T J against Eigen's product.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "kinsynth/runtime/runtime.hpp"

namespace kinsynth {
namespace {

constexpr int P = 12;
using Matrix = Eigen::Matrix<double, P, P>;
using Vector = Eigen::Matrix<double, P, 1>;

// A stacked Jacobian of `rows` rows whose columns have the spread of units
// of an identification (1e-3 to 1e3), and the R of its Householder QR.
Eigen::MatrixXd stacked_jacobian(int rows, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd J(rows, P);
  for (Eigen::Index r = 0; r < J.rows(); ++r)
    for (Eigen::Index c = 0; c < P; ++c) J(r, c) = normal(rng);
  for (Eigen::Index c = 0; c < P; ++c) J.col(c) *= std::pow(10.0, static_cast<double>(c % 7) - 3.0);
  return J;
}

Matrix qr_factor(const Eigen::MatrixXd& J) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
  return qr.matrixQR().topRows(P).triangularView<Eigen::Upper>();
}

TEST_CASE("the scaled Cholesky solves and inverts as Eigen's LDLT does, and refuses a singular matrix") {
  std::mt19937 rng(5);
  const Eigen::MatrixXd J = stacked_jacobian(300, rng);
  const Matrix A = J.transpose() * J;
  Vector b = Vector::Random();
  runtime::ScaledCholesky<P> cholesky;
  REQUIRE(cholesky.compute(A));
  CHECK_FALSE(runtime::is_singular(cholesky));
  const Vector expected = A.ldlt().solve(b);
  cholesky.solve_in_place(b);
  // Condition of A ~1e12 unscaled, ~10 scaled: both solutions are accurate
  // to ~1e-15 relative per component after scaling; 1e-10 leaves margin.
  CHECK(((b - expected).array().abs() / expected.array().abs()).maxCoeff() < 1e-10);
  const Vector inverse_diagonal = A.inverse().diagonal();
  Vector work;
  for (int i = 0; i < P; ++i)
    CHECK(cholesky.inverse_diagonal(i, work) == doctest::Approx(inverse_diagonal[i]).epsilon(1e-10));

  // Two equal columns: the later one's pivot is at the rounding level.
  Eigen::MatrixXd dependent = J;
  dependent.col(7) = dependent.col(2);
  const Matrix singular = dependent.transpose() * dependent;
  CHECK((!cholesky.compute(singular) || runtime::is_singular(cholesky)));
  Matrix zero_column = A;
  zero_column.row(4).setZero();
  zero_column.col(4).setZero();
  CHECK_FALSE(cholesky.compute(zero_column));
}

TEST_CASE("the one-sided Jacobi SVD gives Eigen's singular values, the small ones to relative precision") {
  std::mt19937 rng(6);
  const Eigen::MatrixXd J = stacked_jacobian(200, rng);
  // Column-graded, B D with B of modest condition and D from 1 down to
  // 1e-9: the singular values span nine decades, and Jacobi methods give
  // the small ones to the relative precision of B's condition.
  const Matrix B = qr_factor(Eigen::MatrixXd::Random(200, P));
  Vector grading;
  for (int i = 0; i < P; ++i) grading[i] = std::pow(10.0, -9.0 * i / (P - 1));
  const Matrix graded = B * grading.asDiagonal();
  for (const Matrix& m : {qr_factor(J), graded}) {
    runtime::JacobiSvd<P> svd;
    REQUIRE(svd.compute(m));
    const Vector expected = Eigen::JacobiSVD<Matrix>(m).singularValues();
    // Both are Jacobi methods, accurate to a few ulp times the condition
    // of the column-scaled matrix (below 10 here): 1e-11 relative.
    for (int i = 0; i < P; ++i) CHECK(svd.singular_values()[i] == doctest::Approx(expected[i]).epsilon(1e-11));
  }
  runtime::JacobiSvd<P> svd;
  Matrix with_nan = graded;
  with_nan(3, 3) = std::nan("");
  CHECK_FALSE(svd.compute(with_nan));
  // Far from 1, where squared norms and their products would overflow or
  // underflow: the singular values scale with the matrix (by a power of
  // two, exactly), to the same precision.
  REQUIRE(svd.compute(graded));
  const Vector unscaled = svd.singular_values();
  for (int exponent : {700, -700, 250, -250}) {
    REQUIRE(svd.compute(std::ldexp(1.0, exponent) * graded));
    for (int i = 0; i < P; ++i) {
      const double expected = std::ldexp(unscaled[i], exponent);
      CHECK(std::abs(svd.singular_values()[i] - expected) <= 1e-13 * expected);
    }
  }
}

TEST_CASE("the covariance from the normal equations is that of J_a's QR factor where it is taken, and refused where not") {
  std::mt19937 rng(7);
  runtime::CovarianceWorkspace<P> ws;
  Matrix from_information, from_factor;
  runtime::RankVerdict fast;
  const double sigma = 3e-5;

  SUBCASE("well conditioned, whatever the units: taken, and equal to the tolerance") {
    const Eigen::MatrixXd J = stacked_jacobian(3000, rng);
    const Matrix A = J.transpose() * J;
    REQUIRE(runtime::covariance_from_information<P>(A, 3000.0, sigma, ws, from_information, fast));
    const runtime::RankVerdict exact = runtime::covariance_from_factor<P>(qr_factor(J), sigma, ws, from_factor);
    CHECK(fast.rank == exact.rank);
    CHECK(fast.condition_number == doctest::Approx(exact.condition_number).epsilon(runtime::information_relative_tolerance));
    // The stated bound, per entry relative to the diagonal it sits between.
    for (int i = 0; i < P; ++i)
      for (int j = 0; j < P; ++j)
        CHECK(std::abs(from_information(i, j) - from_factor(i, j)) <=
              runtime::information_relative_tolerance * std::sqrt(from_factor(i, i) * from_factor(j, j)));
  }
  SUBCASE("two nearly dependent columns (scaled condition ~1e6): refused; J_a itself decides") {
    Eigen::MatrixXd J = stacked_jacobian(3000, rng);
    J.col(5) = J.col(1) / J.col(1).norm() * J.col(5).norm() + 1e-6 * J.col(5);
    const Matrix A = J.transpose() * J;
    CHECK_FALSE(runtime::covariance_from_information<P>(A, 3000.0, sigma, ws, from_information, fast));
    CHECK(runtime::covariance_from_factor<P>(qr_factor(J), sigma, ws, from_factor).full());
  }
  SUBCASE("a zero column: refused") {
    Eigen::MatrixXd J = stacked_jacobian(3000, rng);
    J.col(9).setZero();
    const Matrix A = J.transpose() * J;
    CHECK_FALSE(runtime::covariance_from_information<P>(A, 3000.0, sigma, ws, from_information, fast));
    CHECK(runtime::covariance_from_factor<P>(qr_factor(J), sigma, ws, from_factor).zero_columns == 1);
  }
}

// The lane-wise fold of J^T J and J^T r against Eigen's products, for
// several sizes, over three batches (the lanes accumulate across them; the
// last has no residuals): the
// lower triangle gains J^T J (to rounding of sums taken in another order),
// the strict upper triangle is left alone, and g gains J^T r. With
// `sparse`, about a third of the entries (some columns entirely) are marked
// as zero in every measurement: the fold must take none of their products
// (it is given NaN there, and Eigen zeros) and every other one.
template <int M, int P>
void check_gram_lanes(std::mt19937& rng, bool sparse) {
  constexpr int batch = 8;
  std::normal_distribution<double> normal;
  // Element by element: column r P + i holds entry (r, i) of the batch's
  // M x P Jacobians, one row per measurement.
  using Batch = Eigen::Matrix<double, batch, M * P>;
  using Residuals = Eigen::Matrix<double, batch, M>;
  const Eigen::MatrixXd start = Eigen::MatrixXd::NullaryExpr(P, P, [&] { return normal(rng); });
  const Eigen::VectorXd g_start = Eigen::VectorXd::NullaryExpr(P, [&] { return normal(rng); });
  Eigen::MatrixXd A = start;
  Eigen::VectorXd g = g_start;
  Eigen::MatrixXd expected = start;
  Eigen::VectorXd g_expected = g_start;
  Eigen::VectorXd lanes = Eigen::VectorXd::Zero(runtime::kernels::gram_lane_count<P>);
  Eigen::VectorXd gradient_lanes = Eigen::VectorXd::Zero(runtime::kernels::vector_lane_count<P>);
  std::array<unsigned, P> column_rows;
  column_rows.fill(runtime::kernels::all_rows<M>);
  if (sparse) {
    std::bernoulli_distribution zero(1.0 / 3.0);
    for (int i = 0; i < P; ++i)
      for (int row = 0; row < M; ++row)
        if (zero(rng) || i % 7 == 3) column_rows[static_cast<std::size_t>(i)] &= ~(1u << row);
  }
  for (int round = 0; round < 3; ++round) {
    Batch X = Batch::NullaryExpr([&] { return normal(rng); });
    Batch marked = X;
    for (int i = 0; i < P; ++i)
      for (int row = 0; row < M; ++row)
        if ((column_rows[static_cast<std::size_t>(i)] >> row & 1u) == 0u) {
          X.col(row * P + i).setZero();
          marked.col(row * P + i).setConstant(std::numeric_limits<double>::quiet_NaN());
        }
    const Residuals R = Residuals::NullaryExpr([&] { return normal(rng); });
    // The third batch without residuals: J^T J alone.
    const bool with_residuals = round < 2;
    runtime::kernels::add_normal_equation_lanes<M, P, batch>(marked.data(), with_residuals ? R.data() : nullptr,
                                                             column_rows.data(), lanes.data(), gradient_lanes.data());
    // The same measurements stacked: row k M + r is row r of measurement k.
    Eigen::MatrixXd J(batch * M, P);
    Eigen::VectorXd r(batch * M);
    for (int k = 0; k < batch; ++k)
      for (int row = 0; row < M; ++row) {
        r(k * M + row) = R(k, row);
        for (int i = 0; i < P; ++i) J(k * M + row, i) = X(k, row * P + i);
      }
    expected += J.transpose() * J;
    if (with_residuals) g_expected += J.transpose() * r;
  }
  runtime::kernels::add_gram_lane_sums<P>(lanes.data(), A.data());
  runtime::kernels::add_vector_lane_sums<P>(gradient_lanes.data(), g.data());
  for (int c = 0; c < P; ++c)
    for (int i = 0; i < P; ++i) {
      if (i >= c)
        CHECK(std::abs(A(i, c) - expected(i, c)) <= 1e-13 * (1.0 + std::abs(expected(i, c))));
      else
        CHECK(A(i, c) == start(i, c));
    }
  for (int i = 0; i < P; ++i) CHECK(std::abs(g(i) - g_expected(i)) <= 1e-13 * (1.0 + std::abs(g_expected(i))));
}

TEST_CASE("the lane-wise fold adds the lower triangle of J^T J and J^T r, and nothing else") {
  std::mt19937 rng(11);
  for (bool sparse : {false, true}) {
    check_gram_lanes<3, 25>(rng, sparse);
    check_gram_lanes<6, 12>(rng, sparse);
    check_gram_lanes<3, 1>(rng, sparse);
    check_gram_lanes<6, 7>(rng, sparse);
  }
}

}  // namespace
}  // namespace kinsynth
