// The per-measurement residual file of `identify --residuals-out`: one
// line per measurement, comma-separated with a header, in SI units
// (metres and radians, as the measurement files):
//
//   pose, <joint variables>, weight, before_x .. before_z [, before_rx ..
//   before_rz], before_norm, before_t_x .., before_t, after_x .., after_norm,
//   after_t_x .., after_t, outlier
//
// pose is 1-based; before_/after_ are the residuals measured - model with
// the starting and the calibrated parameters, _norm their length, _t_<c>
// the standardised residual of each coordinate and _t the measurement's
// (pose_residuals.hpp); weight is the robust loss's weight at the
// estimate; outlier is 1 beyond the report's k.
#pragma once

#include <string>

#include "estimation/pose_residuals.hpp"
#include "model/model.hpp"

namespace kinsynth {

std::string format_residuals_csv(const Model& robot, Measurement m, const Observations& obs,
                                 const ResidualReport& report);

}  // namespace kinsynth
