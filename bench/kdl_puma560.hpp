// The PUMA-560 as an Orocos KDL chain, the external baseline of the
// forward-kinematics benchmarks.
#pragma once

#include <kdl/chain.hpp>

namespace kinsynth::bench {

// The standard DH table of examples/robots/puma560.kin and its tool point
// (0.1 m along axis 6), as KDL segments; the chain's tip is the tool point,
// so KDL's Jacobian refers to the same point as kinsynth's.
KDL::Chain kdl_puma560_chain();

}  // namespace kinsynth::bench
