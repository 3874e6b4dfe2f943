// The start of an identification on a relative rig (a tracker or camera at
// an unknown place): the placement of the measuring frame in closed form,
// as `kinsynth identify` starts it. Least squares from a placement metres
// and many degrees off (the model's nominal placement is the identity)
// need not converge, or may reach other angles that fit as well: a UR5
// seen from 2.3 m, turned 143 deg, ended 9 iterations later with an angle
// pi from the truth. From this start, within the robot's own errors, it
// reached the truth in 4.
//
// Code generated with `--measure relative-pose` or `relative-position`
// carries the placement as its last six parameters, mTx mTy mTz mRx mRy mRz
// (a block [Tx Ty Tz Rx Ry Rz] in front of the robot: a point p of the
// robot's base frame is measured at R p + t). Not part of runtime.hpp (it
// needs Eigen's SVD module; point_registration.hpp).
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "kinsynth/runtime/kinematics_traits.hpp"
#include "kinsynth/runtime/point_registration.hpp"
#include "kinsynth/runtime/so3.hpp"

namespace kinsynth::runtime {

struct MeasuringFrameRegistration {
  // RMS distance between the measured tool points and the registered
  // nominal ones: the robot's errors and the noise (not yet calibrated).
  double rms_residual = 0.0;
  // nullptr when the placement was written; else why not (params untouched).
  const char* problem = nullptr;
};

// Whether the generated model's last six parameters are a measuring frame's placement.
template <GeneratedKinematics K>
constexpr bool has_measuring_frame() {
  if constexpr (requires { K::parameter_names; }) {
    constexpr std::string_view names[6] = {"mTx", "mTy", "mTz", "mRx", "mRy", "mRz"};
    if (K::parameter_count < 6) return false;
    for (int k = 0; k < 6; ++k)
      if (K::parameter_names[static_cast<std::size_t>(K::parameter_count - 6 + k)] != names[k]) return false;
    return true;
  } else {
    return false;
  }
}

// Writes the placement that best maps the tool points of `params`' robot
// (its first parameter_count - 6 values; the placement values are ignored)
// at joint values q onto the measured positions (the first three rows of
// g_measured) into params' last six values. Allocates one 3 x m matrix.
template <GeneratedKinematics K>
MeasuringFrameRegistration register_measuring_frame(const Eigen::Ref<const JointSamples<K>>& q,
                                                    const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                                    ParameterVector<K>& params) {
  MeasuringFrameRegistration out;
  if constexpr (!has_measuring_frame<K>()) {
    out.problem = "the model has no measuring frame (its last six parameters are not mTx .. mRz): generate it "
                  "with --measure relative-pose or relative-position";
    return out;
  } else {
    constexpr int p = K::parameter_count;
    if (q.cols() != g_measured.cols()) {
      out.problem = "the joint samples and the measurements differ in number";
      return out;
    }
    ParameterVector<K> robot = params;
    for (int k = p - 6; k < p; ++k) robot[k] = 0.0;  // the identity placement
    const auto prepared = PreparedParameters<K>::make(robot.data());
    Eigen::Matrix3Xd nominal(3, q.cols());
    double g[K::measurement_size];
    for (Eigen::Index i = 0; i < q.cols(); ++i) {
      K::template measure<double>(q.data() + i * q.outerStride(), prepared, g, nullptr);
      for (int k = 0; k < 3; ++k) nominal(k, i) = g[k];
    }
    const PointRegistration fit = register_points(nominal, g_measured.template topRows<3>(), false);
    if (fit.problem) {
      out.problem = fit.problem;
      return out;
    }
    const Eigen::Vector3d angles = so3::xyz_angles(fit.rotation);
    for (int k = 0; k < 3; ++k) {
      params[p - 6 + k] = fit.translation[k];
      params[p - 3 + k] = angles[k];
    }
    out.rms_residual = fit.rms_residual;
    return out;
  }
}

}  // namespace kinsynth::runtime
