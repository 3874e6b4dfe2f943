#include "estimation/pose_inversion.hpp"

#include <cassert>

#include "kinsynth/runtime/so3.hpp"

namespace kinsynth {

void invert_poses(Observations& obs) {
  assert(obs.measured.rows() == 6);
  for (Eigen::Index i = 0; i < obs.measured.cols(); ++i) {
    const Eigen::Vector3d r = obs.measured.col(i).tail<3>();
    const Eigen::Matrix3d R = runtime::so3::exp(r);
    obs.measured.col(i).head<3>() = -(R.transpose() * obs.measured.col(i).head<3>());
    obs.measured.col(i).tail<3>() = -r;
  }
}

}  // namespace kinsynth
