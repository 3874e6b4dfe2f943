// The parts of `kinsynth identify`'s text report that judge a fit: the
// robust loss used, the conditioning and the correlations of the estimated
// parameters, and the measurements the calibrated model does not explain.
#pragma once

#include <string>

#include "estimation/calibration.hpp"
#include "estimation/pose_residuals.hpp"
#include "estimation/validation.hpp"

namespace kinsynth {

// The loss line; empty for plain least squares.
std::string loss_text(const CalibrationResult& r);

// Condition number of the column-scaled identification Jacobian and the
// most correlated parameter pairs (|rho| > 0.9, at least the top five).
std::string diagnostics_text(const CalibrationResult& r);

// The largest standardised residuals after calibration and the
// measurements beyond k sigma, named by their 1-based line in the data.
std::string residuals_text(const ResidualReport& report, Measurement m);

// A validation's likely bad measurements (validation_outliers of the
// calibrated model against the fit's sigma), named by their number in the
// file with their errors, and the RMS of the others: one sentence, empty
// when there are none.
std::string likely_bad_text(const ModelValidation& calibrated, double sigma, double k);

}  // namespace kinsynth
