#include "kdl_puma560.hpp"

#include <array>
#include <numbers>

#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

namespace kinsynth::bench {

KDL::Chain kdl_puma560_chain() {
  struct DhRow {
    double a, alpha, d;
  };
  constexpr double half_pi = std::numbers::pi / 2;
  constexpr std::array<DhRow, 6> table{{
      {0, half_pi, 0},
      {0.4318, 0, 0},
      {0.0203, -half_pi, 0.15005},
      {0, half_pi, 0.4318},
      {0, -half_pi, 0},
      {0, 0, 0},
  }};
  KDL::Chain chain;
  // A KDL segment is its joint's motion followed by the tip frame, so
  // Rz(q) * DH(a, alpha, d, 0) is the standard DH link Rz(q) Tz(d) Tx(a) Rx(alpha).
  for (const DhRow& row : table)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(row.a, row.alpha, row.d, 0.0)));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(0, 0, 0.1))));
  return chain;
}

}  // namespace kinsynth::bench
