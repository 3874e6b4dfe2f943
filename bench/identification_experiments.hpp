// The data of the full-identification benchmarks, shared by the runtime
// and the Ceres solves so that both fit the same model to the same
// measurements from the same start:
//  - the PUMA-560's reduced position model (25 parameters), 1000 tool
//    positions;
//  - a UR5 measured by a tracker at an unknown place (relative-position
//    rig): its reduced model (21 parameters) and the tracker's placement
//    (6, last), 1000 positions in the tracker's frame, started from the
//    closed-form registration of the nominal tool points, as `kinsynth
//    identify` starts it.
#pragma once

#include <Eigen/Core>

#include "puma560_reduced_position.hpp"
#include "ur5_relative_position.hpp"

namespace kinsynth::bench {

using PumaKinematics = generated::puma560_reduced_position::Kinematics;
using Ur5RelativeKinematics = generated::ur5_relative_position::Kinematics;

inline constexpr int identification_measurements = 1000;

template <class K>
struct IdentificationExperiment {
  Eigen::Matrix<double, K::dof, Eigen::Dynamic> q;
  Eigen::Matrix<double, K::measurement_size, Eigen::Dynamic> g;
  Eigen::Matrix<double, K::parameter_count, 1> start, truth;
};

const IdentificationExperiment<PumaKinematics>& puma_experiment();
const IdentificationExperiment<Ur5RelativeKinematics>& ur5_relative_experiment();

}  // namespace kinsynth::bench
