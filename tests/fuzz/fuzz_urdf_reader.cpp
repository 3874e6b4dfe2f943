// libFuzzer target: the URDF reader (urdfdom underneath) and the model made
// from its chain, on any bytes. A file is refused with a UrdfError naming the
// file, or it becomes a chain and a model; any model it makes has the URDF's
// own kinematics: at joint values within the limits, the model's forward
// kinematics equals the product of the joints' origins and motions, each
// computed from the URDF's definition (a second method). The calibrated-URDF
// export then writes the chain with every joint offset moved: it succeeds
// and reads back (it checks that itself), or refuses with a UrdfError
// naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/Geometry>

#include "io/urdf_chain.hpp"
#include "io/urdf_export.hpp"
#include "kinematics/forward.hpp"

namespace {

// Joint values spread over each joint's range, without a random source, so
// that one input always runs the same check.
double spread(const kinsynth::UrdfJoint& joint, int trial) {
  const double fraction = (trial + 1) / 4.0;  // 1/4, 1/2, 3/4 of the range
  if (joint.type == kinsynth::UrdfJoint::Type::Continuous || !(joint.upper > joint.lower)) return 2.0 * fraction - 1.0;
  return joint.lower + fraction * (joint.upper - joint.lower);
}

// The comparison is meaningful where every number of the chain is of a size
// a robot has; beyond it, rounding of the products dominates.
bool modest(const kinsynth::UrdfChain& chain) {
  for (const kinsynth::UrdfJoint& joint : chain.joints) {
    if (!joint.origin.matrix().allFinite() || joint.origin.translation().cwiseAbs().maxCoeff() > 1e3) return false;
    if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || std::abs(joint.lower) > 1e3 ||
        std::abs(joint.upper) > 1e3)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  kinsynth::UrdfChain chain;
  kinsynth::Model model;
  try {
    chain = kinsynth::parse_urdf_chain(xml, "fuzz.urdf");
    model = kinsynth::model_from_urdf_chain(chain);
  } catch (const kinsynth::ModelError& e) {
    // Every refusal names the file it refuses.
    if (std::string(e.what()).find("fuzz.urdf") == std::string::npos) {
      std::fprintf(stderr, "a refusal that does not name the file: %s\n", e.what());
      std::abort();
    }
    return 0;
  }
  if (!modest(chain)) return 0;
  const Eigen::VectorXd params = model.nominal_parameters();
  Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
    Eigen::Index k = 0;
    for (const kinsynth::UrdfJoint& joint : chain.joints) {
      const double value = joint.moves() ? spread(joint, trial) : 0.0;
      if (joint.moves()) q[k++] = value;
      expected = expected * kinsynth::joint_transform(joint, value);
    }
    if (k != q.size()) {
      std::fprintf(stderr, "the model has %td joints, the chain %td moving joints\n", q.size(), k);
      std::abort();
    }
    const Eigen::Isometry3d got = kinsynth::forward_kinematics(model, q, params);
    const double scale = 1.0 + expected.translation().norm();
    const double difference = (got.matrix() - expected.matrix()).cwiseAbs().maxCoeff();
    // 1e-9 relative: a chain of at most a few hundred products of unit
    // rotations loses a few ulps each; a wrong axis or origin is off by O(1).
    if (!(difference <= 1e-9 * scale)) {
      std::fprintf(stderr, "model and URDF disagree by %g at trial %d\n", difference, trial);
      std::abort();
    }
  }
  kinsynth::Model calibrated = model;
  for (kinsynth::Parameter& p : calibrated.parameters) p.nominal += 1e-3;
  try {
    (void)kinsynth::calibrated_urdf(xml, chain, calibrated);
  } catch (const kinsynth::UrdfError& e) {
    if (std::string(e.what()).find("fuzz.urdf") == std::string::npos) {
      std::fprintf(stderr, "an export refusal that does not name the file: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
