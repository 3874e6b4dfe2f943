// Pose measurements taken the other way round: a camera on the flange
// reports the fixed target it sees in its own frame, the measuring frame
// in the end frame, where the rig's convention (Observations) is the end
// frame in the measuring frame. Inverting each pose turns one into the
// other, so that a camera on the flange is the relative-pose rig whose
// measuring frame is the target and whose tool is the camera.
#pragma once

#include "estimation/least_squares.hpp"

namespace kinsynth {

// Every measured pose (p, r) replaced by its inverse (-R^T p, -r), with R
// the rotation of the rotation vector r (runtime::inverse_pose, which code
// on a controller calls too). The data must be poses (six rows).
void invert_poses(Observations& obs);

}  // namespace kinsynth
