// The HTML report of `kinsynth identify --report DIR`: the estimates with
// error bars, and the residual of every pose before and after calibration.
#pragma once

#include <ostream>
#include <string>

#include <Eigen/Core>

#include "estimation/least_squares.hpp"
#include "model/model.hpp"

namespace kinsynth::cli {

void write_identify_report(const std::string& dir, const std::string& title, const Model& model, Measurement kind,
                           const Observations& observations, const EstimationSummary& estimate,
                           const Eigen::MatrixXd& covariance, std::ostream& note);

}  // namespace kinsynth::cli
