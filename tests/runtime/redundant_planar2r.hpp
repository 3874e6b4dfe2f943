// The planar arm with a base rotation Rz0 in front of Rz(q1): Rz0 and dq1
// only ever appear as their sum, the paper's example of semi-identifiable
// parameters, so J_a^T J_a is singular by construction.
#pragma once

#include "planar2r_closed_form.hpp"

namespace kinsynth::testing {

// Parameters (x0, y0, Rz0, dq1, a1, dq2, a2).
struct RedundantPlanar2r {
  static constexpr int dof = 2;
  static constexpr int parameter_count = 7;
  static constexpr int measurement_size = 3;

  template <class T>
  static void measure(const T* q, const T* p, T* g, T* J) noexcept {
    const T merged[6] = {p[0], p[1], p[2] + p[3], p[4], p[5], p[6]};
    T J6[3 * 6];
    Planar2rPosition::measure(q, merged, g, J ? J6 : nullptr);
    if (!J) return;
    for (int r = 0; r < 3; ++r) {
      const int from[7] = {0, 1, 2, 2, 3, 4, 5};
      for (int k = 0; k < 7; ++k) J[r * 7 + k] = J6[r * 6 + from[k]];
    }
  }
};

}  // namespace kinsynth::testing
