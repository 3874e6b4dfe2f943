// A rigid transform written as one block [Tx Ty Tz Rx Ry Rz] of the complete
// model: translation first, then R = Rx(a) Ry(b) Rz(c).
#pragma once

#include <array>

#include <Eigen/Geometry>

namespace kinsynth {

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

}  // namespace kinsynth
