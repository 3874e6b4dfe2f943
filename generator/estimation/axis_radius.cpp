#include "estimation/axis_radius.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "error/internal_error.hpp"
#include "kinematics/forward.hpp"

namespace kinsynth {

double tool_point_axis_radius(const Model& model, std::size_t joint, const Eigen::VectorXd& q) {
  KINSYNTH_ASSERT_INVARIANT(joint < model.joints.size(), "joint " + std::to_string(joint) + " of a model with " +
                                                              std::to_string(model.joints.size()) + " joints");
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(model, q, model.nominal_parameters(), frames);
  std::size_t factor = 0;
  for (std::size_t k = 0; k < model.factors.size(); ++k)
    if (model.factors[k].kind == Factor::Kind::Joint && model.factors[k].index == joint) factor = k;
  const Eigen::Isometry3d& f = frames[factor];
  const Eigen::Vector3d axis = f.linear().col(static_cast<int>(model.joints[joint].axis));
  const Eigen::Vector3d d = frames.back() * model.tool_point_or_origin() - f.translation();
  return (d - axis * axis.dot(d)).norm();
}

}  // namespace kinsynth
