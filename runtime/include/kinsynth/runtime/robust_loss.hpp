// Robust losses for the identification, in the manner of Ceres'
// LossFunction: the cost of one measurement i is rho(s_i), s_i = r_i^T r_i
// the squared norm of its whole residual (3 coordinates of a position, 6 of
// a pose), so that a measurement is kept or discounted as one.
//
// With a scale a (in the residual's units), for s <= a^2 every loss is
// s to first order; beyond, it grows more slowly than s:
//
//   squared  rho = s                                  rho' = 1
//   huber    rho = s (s <= a^2), 2 a sqrt(s) - a^2     rho' = 1, a / sqrt(s)
//   cauchy   rho = a^2 log(1 + s / a^2)                rho' = 1 / (1 + s / a^2)
//   soft-l1  rho = 2 a^2 (sqrt(1 + s / a^2) - 1)       rho' = 1 / sqrt(1 + s / a^2)
//
// The solver minimises F = sum rho(s_i) by iteratively reweighted least
// squares: measurement i enters the normal equations with the weight
// w_i = rho'(s_i), J^T W J and J^T W r. J^T W r is exactly half the
// negative gradient of F; J^T W J leaves out Triggs' second-order term
// 2 rho'' J^T r r^T J, which for these concave losses (rho'' <= 0) only
// keeps the model of F a majoriser, so every accepted step lowers F.
#pragma once

#include <cmath>

namespace kinsynth::runtime {

enum class LossKind { Squared, Huber, Cauchy, SoftL1 };

inline const char* loss_name(LossKind k) {
  constexpr const char* names[] = {"squared", "huber", "cauchy", "soft-l1"};  // in LossKind's order
  return names[static_cast<int>(k)];
}

struct LossValue {
  double rho = 0;     // the measurement's cost
  double weight = 1;  // rho'(s), its weight in the normal equations
};

struct RobustLoss {
  LossKind kind = LossKind::Squared;
  double scale = 1.0;  // a, in the residual's units (metres, radians)

  bool is_squared() const noexcept { return kind == LossKind::Squared; }

  LossValue operator()(double s) const noexcept {
    const double a2 = scale * scale;
    switch (kind) {
      case LossKind::Squared: return {s, 1.0};
      case LossKind::Huber: {
        if (s <= a2) return {s, 1.0};
        const double root = std::sqrt(s);
        return {2.0 * scale * root - a2, scale / root};
      }
      case LossKind::Cauchy: return {a2 * std::log1p(s / a2), 1.0 / (1.0 + s / a2)};
      case LossKind::SoftL1: {
        const double root = std::sqrt(1.0 + s / a2);
        return {2.0 * a2 * (root - 1.0), 1.0 / root};
      }
    }
    return {s, 1.0};
  }
};

}  // namespace kinsynth::runtime
