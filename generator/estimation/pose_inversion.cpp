#include "estimation/pose_inversion.hpp"

#include "kinsynth/runtime/pose_inverse.hpp"

namespace kinsynth {

void invert_poses(Observations& obs) { runtime::invert_pose_columns(obs.measured); }

}  // namespace kinsynth
