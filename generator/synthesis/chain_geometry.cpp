#include "synthesis/chain_geometry.hpp"

#include <cmath>

#include "kinematics/forward.hpp"
#include "kinematics/resolution.hpp"

namespace kinsynth {

bool are_parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm() < axis_tolerance;
}

bool are_perpendicular(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::abs(a.dot(b)) < axis_tolerance;
}

ChainGeometry nominal_chain_geometry(const Model& model) {
  ChainGeometry g;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.dof()));
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(model, q, model.nominal_parameters(), frames);
  g.blocks.assign(model.dof() + 1, {});
  g.parameter_line.assign(model.parameters.size(), {});
  g.joint_line.assign(model.dof(), {});
  std::size_t block = 0;
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    if (f.kind == Factor::Kind::Constant) continue;
    // The frame right after a factor carries the factor's axis; a rotation's
    // line passes through that frame's origin.
    const MotionLine line{f.motion.motion, frames[k].linear().col(static_cast<int>(f.motion.axis)),
                          frames[k].translation()};
    if (f.kind == Factor::Kind::Joint) {
      g.joint_line[f.index] = line;
      g.parameter_line[model.joints[f.index].offset] = line;
      block = f.index + 1;
    } else {
      g.parameter_line[f.index] = line;
      g.blocks[block].push_back(f.index);
    }
  }
  const Eigen::Isometry3d end = frames.empty() ? Eigen::Isometry3d::Identity() : frames.back();
  g.tool_point = end * model.tool_point_or_origin();
  g.coincidence_tolerance = on_axis_tolerance(model, model.tool_point_or_origin());
  return g;
}

}  // namespace kinsynth
