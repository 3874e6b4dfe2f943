// The paper's simulation model (section 7) written by hand in closed form,
// in the shape of a generated model's `Kinematics` struct: the planar arm
// Tx0 Ty0 Rz(q1) Tx1 Rz(q2) Tx2 with the six parameters
// (x0, y0, dq1, a1, dq2, a2).
#pragma once

#include <array>
#include <cmath>

namespace kinsynth::testing {

inline constexpr std::array<double, 6> planar2r_nominal{0.0, 0.0, 0.0, 0.25, 0.0, 0.16};

// Tool position (x, y, 0) and, for Pose, the rotation vector (0, 0, t12)
// with t12 wrapped into (-pi, pi], as a generated `measure` writes it.
template <int MeasurementSize>
struct Planar2r {
  static constexpr int dof = 2;
  static constexpr int parameter_count = 6;
  static constexpr int measurement_size = MeasurementSize;
  static constexpr const auto& model_parameters = planar2r_nominal;

  template <class T>
  static void measure(const T* q, const T* p, T* g, T* J) noexcept {
    const T t1 = q[0] + p[2], t12 = t1 + q[1] + p[4];
    const T c1 = std::cos(t1), s1 = std::sin(t1), c12 = std::cos(t12), s12 = std::sin(t12);
    const T a1 = p[3], a2 = p[5];
    if (g) {
      g[0] = p[0] + a1 * c1 + a2 * c12;
      g[1] = p[1] + a1 * s1 + a2 * s12;
      g[2] = 0;
      if constexpr (MeasurementSize == 6) {
        g[3] = 0;
        g[4] = 0;
        g[5] = std::atan2(s12, c12);
      }
    }
    if (J) {
      constexpr int n = parameter_count;
      for (int k = 0; k < MeasurementSize * n; ++k) J[k] = 0;
      // d/d(x0, y0, dq1, a1, dq2, a2) of x and y
      const T x_dq1 = -a1 * s1 - a2 * s12, y_dq1 = a1 * c1 + a2 * c12;
      const T row_x[n] = {1, 0, x_dq1, c1, -a2 * s12, c12};
      const T row_y[n] = {0, 1, y_dq1, s1, a2 * c12, s12};
      for (int k = 0; k < n; ++k) {
        J[k] = row_x[k];
        J[n + k] = row_y[k];
      }
      if constexpr (MeasurementSize == 6) {
        J[5 * n + 2] = 1;  // both joint offsets turn the end frame about z
        J[5 * n + 4] = 1;
      }
    }
  }
};

using Planar2rPosition = Planar2r<3>;
using Planar2rPose = Planar2r<6>;

}  // namespace kinsynth::testing
