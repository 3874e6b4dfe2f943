// The PUMA-560's reduced position model (25 parameters, what `kinsynth
// synthesize --measure position` gives) as an Orocos KDL chain, and its
// identification Jacobian by central finite differences as a KDL user
// would compute it: each parameter perturbed in turn, only the segment that
// holds it rebuilt, and the forward kinematics run twice.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntarray.hpp>

#include "model/model.hpp"

namespace kinsynth::bench {

class KdlReducedChain {
 public:
  // `parameters`: all of the model's parameters, Model::parameters order.
  KdlReducedChain(const Model& model, const Eigen::VectorXd& parameters);
  // The solver refers to this object's chain.
  KdlReducedChain(const KdlReducedChain&) = delete;
  KdlReducedChain& operator=(const KdlReducedChain&) = delete;

  // The tool point at joint values q.
  Eigen::Vector3d position(const KDL::JntArray& q);
  // 3 x 25, the model's free-parameter order; step in m or rad.
  void identification_jacobian(const KDL::JntArray& q, double step, Eigen::Matrix<double, 3, 25>& J);

 private:
  // Segment k's constant frame from its factors' values.
  KDL::Frame block_frame(std::size_t segment) const;
  void rebuild(std::size_t segment);

  struct Factor {
    char motion;  // 'T' or 'R'
    int axis;     // 0, 1, 2
    double value;
  };
  // Segment 0 is the base block (no joint); segment k (1..6) joint k and the
  // block after it, led by the joint's offset Rz(dq_k), the last one ending
  // at the tool point.
  std::vector<std::vector<Factor>> blocks_;
  // Per free parameter: the segment and factor it is, or the joint whose
  // offset it is (segment -1).
  struct Place {
    int segment, factor, joint;
  };
  std::vector<Place> places_;
  KDL::Chain chain_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::JntArray shifted_;
  KDL::Frame end_;
};

}  // namespace kinsynth::bench
