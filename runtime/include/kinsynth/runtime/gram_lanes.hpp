// J^T J and J^T r of a batch of measurements held element by element, as the
// generated batch functions write them with support::element_major: the
// Batch values of element e (row r, parameter i: e = r P + i) of the batch's
// M x P Jacobians are contiguous, at X + e Batch. Lane l of a SIMD vector
// then always holds the same measurement of the batch, so J^T J is summed
// lane by lane with one vector multiply-add per vector of products, without
// the short horizontal sums of a dot product, and the lanes are added up
// once per evaluation rather than once per batch.
//
// Against the rank updates it replaced (J row-major, four rows at a time into
// each column of the lower triangle), at P = 25, M = 3, Batch = 8, in one
// microbenchmark run: 0.74x the time at -O3 for SSE2, 0.55x for AVX2, 0.63x
// at -O2.
//
// Eigen's packet primitives are what vectorise it for whichever instruction
// set the build targets; loads and stores are unaligned ones, because the
// build may keep Eigen's alignment at 16 bytes with 32-byte vectors
// (KINSYNTH_ARCH, for the ABI of Debian's KDL and Ceres).
#pragma once

#include "kinsynth/runtime/dense_kernels.hpp"

namespace kinsynth::runtime::kernels {

// The lane accumulators of a P-parameter J^T J: one vector per entry (i, j)
// of the lower triangle (j <= i), entry (i, j) at vector i (i + 1) / 2 + j.
template <int P>
inline constexpr int gram_lane_count = packet_size * (P * (P + 1) / 2);

// The lane accumulators of a P-vector J^T r: one vector per entry.
template <int P>
inline constexpr int vector_lane_count = packet_size * P;

// A row mask with every one of M rows.
template <int M>
inline constexpr unsigned all_rows = (1u << M) - 1u;

namespace detail {

// acc += the lane-wise products of column j with column i (held in a), over
// the rows in `rows`.
template <int M, int P, int Batch>
inline Packet add_entry(const Packet (&a)[M][Batch / packet_size], const double* X, int j, unsigned rows,
                        Packet acc) noexcept {
  constexpr int vectors = Batch / packet_size;
  for (int r = 0; r < M; ++r) {
    if ((rows >> r & 1u) == 0u) continue;
    const double* b = X + (r * P + j) * Batch;
    for (int c = 0; c < vectors; ++c)
      acc = Eigen::internal::pmadd(a[r][c], Eigen::internal::ploadu<Packet>(b + c * packet_size), acc);
  }
  return acc;
}

}  // namespace detail

// gram += lane-wise products of the batch's columns i and j, for each
// entry (i, j) of the lower triangle, summed over the M rows; and, where R
// is given, gradient += the lane-wise products of column i with the
// residuals (J^T r: R is held like X, the Batch values of residual row r at
// R + r Batch), taken while column i is loaded for J^T J anyway.
//
// column_rows says which rows of each Jacobian column can be nonzero: bit
// r of column_rows[i] is set where entry (r, i) can be. The products of an
// entry that is zero at every pose are left out (a base translation's
// column has one nonzero row of three: the PUMA-560's position model skips
// 170 of its 975 products per measurement), every other product is taken.
template <int M, int P, int Batch>
void add_normal_equation_lanes(const double* X, const double* R, const unsigned* column_rows, double* gram,
                               double* gradient) noexcept {
  static_assert(Batch % packet_size == 0, "a batch is a whole number of vectors");
  static_assert(M <= 8, "a row mask has a bit per measured coordinate");
  constexpr int vectors = Batch / packet_size;
  using Eigen::internal::pmadd;
  using Eigen::internal::ploadu;
  using Eigen::internal::pstoreu;
  for (int i = 0; i < P; ++i) {
    const unsigned rows_i = column_rows[i];
    if (rows_i == 0u) continue;
    // Column i, held across the row of the triangle.
    Packet a[M][vectors];
    for (int r = 0; r < M; ++r)
      for (int c = 0; c < vectors; ++c) a[r][c] = ploadu<Packet>(X + (r * P + i) * Batch + c * packet_size);
    if (R != nullptr) {
      Packet acc = ploadu<Packet>(gradient + i * packet_size);
      for (int r = 0; r < M; ++r) {
        if ((rows_i >> r & 1u) == 0u) continue;
        for (int c = 0; c < vectors; ++c) acc = pmadd(a[r][c], ploadu<Packet>(R + r * Batch + c * packet_size), acc);
      }
      pstoreu(gradient + i * packet_size, acc);
    }
    double* row = gram + (i * (i + 1) / 2) * packet_size;
    int j = 0;
    while (j <= i) {
      const unsigned shared = rows_i & column_rows[j];
      if (shared == all_rows<M> && j + 1 <= i && (rows_i & column_rows[j + 1]) == all_rows<M>) {
        // Two entries with every row at a time, sharing column i's loads.
        Packet acc0 = ploadu<Packet>(row + j * packet_size);
        Packet acc1 = ploadu<Packet>(row + (j + 1) * packet_size);
        for (int r = 0; r < M; ++r) {
          const double* b = X + (r * P + j) * Batch;
          for (int c = 0; c < vectors; ++c) {
            acc0 = pmadd(a[r][c], ploadu<Packet>(b + c * packet_size), acc0);
            acc1 = pmadd(a[r][c], ploadu<Packet>(b + Batch + c * packet_size), acc1);
          }
        }
        pstoreu(row + j * packet_size, acc0);
        pstoreu(row + (j + 1) * packet_size, acc1);
        j += 2;
        continue;
      }
      if (shared != 0u)
        pstoreu(row + j * packet_size,
                detail::add_entry<M, P, Batch>(a, X, j, shared, ploadu<Packet>(row + j * packet_size)));
      ++j;
    }
  }
}

// A (column-major P x P, lower triangle) += the lane sums of `lanes`.
template <int P>
void add_gram_lane_sums(const double* lanes, double* A) noexcept {
  for (int i = 0; i < P; ++i)
    for (int j = 0; j <= i; ++j)
      A[i + j * P] += Eigen::internal::predux(Eigen::internal::ploadu<Packet>(lanes + (i * (i + 1) / 2 + j) * packet_size));
}

// g += the lane sums of `lanes` (vector_lane_count<P> values).
template <int P>
void add_vector_lane_sums(const double* lanes, double* g) noexcept {
  for (int i = 0; i < P; ++i) g[i] += Eigen::internal::predux(Eigen::internal::ploadu<Packet>(lanes + i * packet_size));
}

}  // namespace kinsynth::runtime::kernels
