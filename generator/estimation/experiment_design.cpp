#include "estimation/experiment_design.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "error/error.hpp"

namespace kinsynth {
namespace {

void check(int m, double lower, double upper) {
  if (m < 2) throw InputError("an axis plan needs at least two readings, got " + std::to_string(m));
  if (!(lower < upper)) throw InputError("an axis plan needs a joint range with lower < upper");
}

// log det of the in-plane information of a revolute axis (the 2x2 covariance
// of the unit vectors): the quantity eq. (26) maximises.
double circle_information(const std::vector<double>& q) {
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (double v : q) mean += Eigen::Vector2d(std::cos(v), std::sin(v));
  mean /= static_cast<double>(q.size());
  for (double v : q) {
    const Eigen::Vector2d d = Eigen::Vector2d(std::cos(v), std::sin(v)) - mean;
    s += d * d.transpose();
  }
  return std::log(std::max(s.determinant(), 1e-300));
}

// Coordinate ascent over readings clamped to the range: each reading in turn
// moves to the best of a fine grid over the range; repeated until no reading
// moves. The objective is smooth and the grid fine, so this finds the
// optimum of the small problems met here (m <= a few dozen).
std::vector<double> optimise_in_range(std::vector<double> q, double lower, double upper) {
  constexpr int grid = 720;
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool moved = false;
    for (double& v : q) {
      double best = v, best_value = circle_information(q);
      const double keep = v;
      for (int k = 0; k <= grid; ++k) {
        v = lower + (upper - lower) * k / grid;
        const double value = circle_information(q);
        if (value > best_value + 1e-12) {
          best_value = value;
          best = v;
        }
      }
      v = best;
      moved = moved || best != keep;
    }
    if (!moved) break;
  }
  return q;
}

}  // namespace

std::vector<double> uniform_axis_readings(JointType type, int m, double lower, double upper) {
  check(m, lower, upper);
  std::vector<double> q(static_cast<std::size_t>(m));
  constexpr double turn = 2.0 * std::numbers::pi;
  // 1e-9 rad below a full turn the two ends are still distinct angles.
  const bool full_turn = type == JointType::Revolute && upper - lower >= turn - 1e-9;
  for (int i = 0; i < m; ++i)
    q[static_cast<std::size_t>(i)] = full_turn ? lower + turn * i / m : lower + (upper - lower) * i / (m - 1);
  return q;
}

std::vector<double> optimal_axis_readings(JointType type, int m, double lower, double upper) {
  check(m, lower, upper);
  std::vector<double> q(static_cast<std::size_t>(m));
  if (type == JointType::Prismatic) {
    // Half at each end (eq. 27 with r = (q_max - q_min) / 2); the odd one
    // out at the lower end.
    for (int i = 0; i < m; ++i) q[static_cast<std::size_t>(i)] = i < (m + 1) / 2 ? lower : upper;
    return q;
  }
  const double step = 2.0 * std::numbers::pi / m;
  const double span = step * (m - 1);
  const double start = 0.5 * (lower + upper) - 0.5 * span;
  for (int i = 0; i < m; ++i) q[static_cast<std::size_t>(i)] = start + step * i;
  if (span <= upper - lower) return q;  // eq. (26'): the equally spaced set fits
  return optimise_in_range(uniform_axis_readings(type, m, lower, upper), lower, upper);
}

double axis_orientation_error(JointType type, const std::vector<double>& readings, double radius, double sigma) {
  const auto m = static_cast<Eigen::Index>(readings.size());
  Eigen::Matrix3Xd p(3, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double q = readings[static_cast<std::size_t>(i)];
    p.col(i) = type == JointType::Revolute ? Eigen::Vector3d(radius * std::cos(q), radius * std::sin(q), 0.0)
                                           : Eigen::Vector3d(0.0, 0.0, q);
  }
  p = p.colwise() - p.rowwise().mean();
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Vector3d v = p.col(i);
    info += v.squaredNorm() * Eigen::Matrix3d::Identity() - v * v.transpose();  // skew(v)^T skew(v)
  }
  // Pseudo-inverse over the observed directions: a line leaves the rotation
  // about itself unobserved (a zero eigenvalue), which is not an error of the
  // axis direction.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(info);
  const double top = eig.eigenvalues().maxCoeff();
  if (top <= 0) throw InputError("axis orientation error: the readings do not move the joint");
  double trace = 0;
  for (int k = 0; k < 3; ++k)
    if (eig.eigenvalues()[k] > 1e-12 * top) trace += 1.0 / eig.eigenvalues()[k];
  return sigma * std::sqrt(trace);
}

std::optional<Eigen::Index> product_plan_size(const std::vector<std::size_t>& sizes, Eigen::Index limit) {
  Eigen::Index count = 1;
  for (std::size_t s : sizes) {
    if (s == 0) return 0;
    // count * s > limit, tested without forming the product.
    if (static_cast<std::size_t>(count) > static_cast<std::size_t>(limit) / s) return std::nullopt;
    count *= static_cast<Eigen::Index>(s);
  }
  return count;
}

Eigen::MatrixXd product_plan(const std::vector<std::vector<double>>& per_joint, Eigen::Index limit) {
  std::vector<std::size_t> sizes;
  std::string product;
  for (const auto& s : per_joint) {
    sizes.push_back(s.size());
    product += (product.empty() ? "" : " x ") + std::to_string(s.size());
  }
  const std::optional<Eigen::Index> size = product_plan_size(sizes, limit);
  if (!size)
    throw InputError("the product plan of " + product + " readings has more than " + std::to_string(limit) +
                     " configurations");
  const Eigen::Index count = *size;
  const auto n = static_cast<Eigen::Index>(per_joint.size());
  Eigen::MatrixXd plan(n, count);
  for (Eigen::Index c = 0; c < count; ++c) {
    Eigen::Index rest = c;
    for (Eigen::Index j = n - 1; j >= 0; --j) {
      const auto& s = per_joint[static_cast<std::size_t>(j)];
      const auto size = static_cast<Eigen::Index>(s.size());
      plan(j, c) = s[static_cast<std::size_t>(rest % size)];
      rest /= size;
    }
  }
  return plan;
}

}  // namespace kinsynth
