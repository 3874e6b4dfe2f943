#include "kinematics/block_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"

namespace kinsynth {
namespace {

double snap_to_zero(double v) { return std::abs(v) < 1e-15 ? 0.0 : v; }

}  // namespace

Eigen::Isometry3d compose_block(const BlockValues& v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 6; ++k) t = t * elementary_transform(elementary_from_index(k), v[static_cast<std::size_t>(k)]);
  return t;
}

BlockValues decompose_block(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  // R = Rx(a) Ry(b) Rz(c) has R(0,2) = sin b, R(1,2) = -sin a cos b,
  // R(2,2) = cos a cos b, R(0,1) = -cos b sin c, R(0,0) = cos b cos c.
  const double sin_b = std::clamp(r(0, 2), -1.0, 1.0);
  const double cos_b = std::hypot(r(0, 0), r(0, 1));
  if (cos_b < 1e-6)
    throw ModelError(fmt::format("a nominal block rotation has Ry = {:+.6g} deg, where Rx and Rz turn about the same "
                                 "axis; the [Tx Ty Tz Rx Ry Rz] block is degenerate there",
                                 std::atan2(sin_b, cos_b) * 180.0 / std::numbers::pi));
  const double a = std::atan2(-r(1, 2), r(2, 2));
  const double b = std::atan2(sin_b, cos_b);
  const double c = std::atan2(-r(0, 1), r(0, 0));
  const Eigen::Vector3d p = t.translation();
  BlockValues v{snap_to_zero(p.x()), snap_to_zero(p.y()), snap_to_zero(p.z()),
                snap_to_zero(a),     snap_to_zero(b),     snap_to_zero(c)};
  const double error = (compose_block(v).matrix() - t.matrix()).cwiseAbs().maxCoeff();
  if (error > 1e-12)
    throw ModelError(fmt::format("block decomposition does not reproduce the nominal transform (error {:.3g})", error));
  return v;
}

}  // namespace kinsynth
