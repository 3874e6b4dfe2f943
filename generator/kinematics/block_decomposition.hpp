// A rigid transform written as one block [Tx Ty Tz Rx Ry Rz] of the complete
// model: translation first, then R = Rx(a) Ry(b) Rz(c).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace kinsynth {

class ModelBuilder;

// Values in the paper's canonical order Tx Ty Tz Rx Ry Rz (metres, radians).
using BlockValues = std::array<double, 6>;

// The XYZ Euler decomposition with b in [-pi/2, pi/2]. Values within 1e-15
// of zero are returned as exactly zero so that nominal blocks print cleanly.
// Throws ModelError when b is within 1e-6 rad of +-pi/2 (Rx and Rz would act
// about the same axis, so the block could not describe every deviation) or
// when the recomposed transform differs from `t` by more than 1e-12.
BlockValues decompose_block(const Eigen::Isometry3d& t);

// Tx Ty Tz Rx Ry Rz applied in that order.
Eigen::Isometry3d compose_block(const BlockValues& v);

// Rx(a) Ry(b) Rz(c) = r to rounding for any rotation, also at and near
// b = +-pi/2 (where only a + c or a - c is determined; at exact gimbal lock
// c is 0). Values within 1e-15 of zero are exactly zero.
std::array<double, 3> xyz_angles(const Eigen::Matrix3d& r);

// Near a middle angle of +-90 deg, the outer angles of an Euler decomposition
// come from matrix entries of size cos(middle), so the entries' rounding (an
// ulp of 1) moves them by about eps / cos(middle). The right angle (a
// multiple of pi/2) within 16 eps / cos(middle) of `angle`, if there is one
// and it is not `angle` itself: what the angle was before that rounding.
std::optional<double> nearby_right_angle(double angle, double cos_middle);

// An angle within 1e-14 of a multiple of pi/2 as that multiple, others as
// they are: pi written with 14 or 15 digits, as xacro and URDF writers print
// it (3.14159265358979 is pi - 3.2e-15), means pi. The change is at most
// 1e-14 rad.
double snap_right_angle(double angle);

// How a block carries its nominal transform. Where the Euler angles are far
// from their singularity (|Ry| <= 45 deg) the rotation parameters carry the
// nominal angles, as the paper writes them. Elsewhere (a right-angle tool
// adaptor, ROS frames with pitch 90 deg) the nominal rotation becomes a
// constant between the translations and the rotation parameters, which are
// then small deviations about the block's end frame (nominal 0): the
// parameters act about the same three axes of the same frame either way, so
// the block describes every deviation at any nominal rotation.
struct BlockForm {
  BlockValues values{};                       // nominal Tx Ty Tz Rx Ry Rz
  std::vector<Elementary> constant_axes;      // the constant rotation, as elementary rotations
  std::vector<double> constant_angles;        // their angles (radians)
};

// Largest |Ry| (radians) kept in the Euler form.
inline constexpr double euler_form_limit = 0.7853981633974483;  // 45 deg

BlockForm block_form(const Eigen::Isometry3d& t);

// Appends the block's factors (Tx Ty Tz, any constant rotation, Rx Ry Rz)
// with their nominal values; `t` is reproduced to 1e-12 or ModelError is thrown.
void append_block(ModelBuilder& builder, const Eigen::Isometry3d& t, int block);

// A value computed from a composition of transforms (a URDF's origins, a
// block's angles) carries a few ulps of rounding: an origin's z of 1.133 -
// 0.8 is 0.33299999999999996, and an rpy yaw of 1.5708 comes back from the
// matrix as 1.5708000000000002. Within 4 ulps of a decimal of at most 15
// significant digits, it is that decimal, so that they read 0.333 and
// 1.5708; the change is below the composition's own rounding. A value
// that is not within 4 ulps of such a decimal stays as computed (pi / 2 is
// 16 ulps from 1.5707963267949, so it keeps its 17 digits), and one below
// 1e-15 is zero.
double tidy_computed(double v);

// Appends `t` as constant factors Tx Ty Tz Rx Ry Rz, leaving out zero values.
void append_constant_transform(ModelBuilder& builder, const Eigen::Isometry3d& t);

}  // namespace kinsynth
