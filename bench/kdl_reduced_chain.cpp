#include "kdl_reduced_chain.hpp"

#include <stdexcept>

#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

namespace kinsynth::bench {
namespace {

// The reduced chain's blocks, factor by factor; the tool point is appended
// to the last block.
//   [Tx Ty Tz Rx Ry]_0 Rz(q1) [Tx Ty Rx]_1 Rz(q2) [Tx Rx Ry]_2 Rz(q3)
//   [Tx Ty Tz Rx]_3 Rz(q4) [Tx Ty Tz Rx]_4 Rz(q5) [Ty Rx]_5 Rz(q6) [Tx Ty]_6
const std::vector<std::vector<std::string>> block_names = {
    {"Tx0", "Ty0", "Tz0", "Rx0", "Ry0"}, {"Tx1", "Ty1", "Rx1"}, {"Tx2", "Rx2", "Ry2"}, {"Tx3", "Ty3", "Tz3", "Rx3"},
    {"Tx4", "Ty4", "Tz4", "Rx4"},        {"Ty5", "Rx5"},        {"Tx6", "Ty6"}};

double value(const Model& model, const Eigen::VectorXd& parameters, const std::string& name) {
  const auto index = model.find_parameter(name);
  if (!index) throw std::runtime_error("KDL reduced chain: the model has no parameter " + name);
  return parameters[static_cast<Eigen::Index>(*index)];
}

KDL::Frame factor_frame(char motion, int axis, double v) {
  if (motion == 'T') {
    KDL::Vector p(0, 0, 0);
    p(axis) = v;
    return KDL::Frame(p);
  }
  switch (axis) {
    case 0: return KDL::Frame(KDL::Rotation::RotX(v));
    case 1: return KDL::Frame(KDL::Rotation::RotY(v));
    default: return KDL::Frame(KDL::Rotation::RotZ(v));
  }
}

}  // namespace

KdlReducedChain::KdlReducedChain(const Model& model, const Eigen::VectorXd& parameters) : fk_(chain_) {
  for (std::size_t b = 0; b < block_names.size(); ++b) {
    std::vector<Factor> block;
    // Joint b's offset starts the block after it: Rz(q) Rz(dq) = Rz(q + dq).
    if (b > 0) block.push_back({'R', 2, value(model, parameters, "dq" + std::to_string(b))});
    const std::vector<std::string>& names = block_names[b];
    for (const std::string& n : names)
      block.push_back({n[0], n[1] - 'x', value(model, parameters, n)});
    blocks_.push_back(block);
  }
  const Eigen::Vector3d tool = model.tool_point_or_origin();
  for (int a = 0; a < 3; ++a) blocks_.back().push_back({'T', a, tool[a]});
  for (const std::size_t index : model.free_parameters()) {
    const std::string& name = model.parameters[index].name;
    Place place{-1, -1, -1};
    // A joint offset's derivative is that of the joint value.
    if (name.rfind("dq", 0) == 0) place.joint = name[2] - '1';
    for (std::size_t b = 0; b < block_names.size(); ++b)
      for (std::size_t f = 0; f < block_names[b].size(); ++f)
        if (block_names[b][f] == name) place.segment = static_cast<int>(b), place.factor = static_cast<int>(f + (b > 0));
    if (place.joint < 0 && place.segment < 0)
      throw std::runtime_error("KDL reduced chain: free parameter " + name + " is not in the reduced chain");
    places_.push_back(place);
  }
  if (places_.size() != 25) throw std::runtime_error("KDL reduced chain: expected 25 free parameters");
  chain_.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), block_frame(0)));
  for (std::size_t k = 1; k < blocks_.size(); ++k)
    chain_.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), block_frame(k)));
  // fk_ holds a reference to chain_ and reads its segments at each call.
  shifted_.resize(chain_.getNrOfJoints());
}

KDL::Frame KdlReducedChain::block_frame(std::size_t segment) const {
  KDL::Frame f = KDL::Frame::Identity();
  for (const Factor& factor : blocks_[segment]) f = f * factor_frame(factor.motion, factor.axis, factor.value);
  return f;
}

void KdlReducedChain::rebuild(std::size_t segment) {
  chain_.segments[segment] = KDL::Segment(chain_.segments[segment].getJoint(), block_frame(segment));
}

Eigen::Vector3d KdlReducedChain::position(const KDL::JntArray& q) {
  fk_.JntToCart(q, end_);
  return {end_.p.x(), end_.p.y(), end_.p.z()};
}

void KdlReducedChain::identification_jacobian(const KDL::JntArray& q, double step, Eigen::Matrix<double, 3, 25>& J) {
  shifted_ = q;
  for (std::size_t k = 0; k < places_.size(); ++k) {
    const Place& place = places_[k];
    Eigen::Vector3d plus, minus;
    if (place.joint >= 0) {
      // A joint offset adds to the joint value.
      const auto j = static_cast<unsigned>(place.joint);
      shifted_(j) = q(j) + step;
      plus = position(shifted_);
      shifted_(j) = q(j) - step;
      minus = position(shifted_);
      shifted_(j) = q(j);
    } else {
      const auto s = static_cast<std::size_t>(place.segment);
      double& v = blocks_[s][static_cast<std::size_t>(place.factor)].value;
      const double original = v;
      v = original + step;
      rebuild(s);
      plus = position(q);
      v = original - step;
      rebuild(s);
      minus = position(q);
      v = original;
      rebuild(s);
    }
    J.col(static_cast<Eigen::Index>(k)) = (plus - minus) / (2 * step);
  }
}

}  // namespace kinsynth::bench
