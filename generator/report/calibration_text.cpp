#include "report/calibration_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "estimation/parameter_correlation.hpp"

namespace kinsynth {

namespace {

// A residual length (or, for pose data, a mixed metre/radian magnitude).
std::string magnitude(double v, Measurement m) {
  return m == Measurement::Position ? fmt::format("{:.4g} mm", v * 1e3) : fmt::format("{:.4g} (m and rad)", v);
}

}  // namespace

std::string loss_text(const CalibrationResult& r) {
  const EstimationSummary& s = r.estimation;
  if (s.loss.is_squared()) return {};
  const Measurement m = observed_quantity(r.kind);
  std::string text = fmt::format("loss: {}, scale {}", runtime::loss_name(s.loss.kind), magnitude(s.loss.scale, m));
  if (r.loss_scale_estimated)
    text += fmt::format(" (estimated: sqrt(chi2_{}(0.95)) x sigma, sigma = 1.4826 MAD of the residual coordinates "
                        "= {}, re-estimated after each reweighted fit)",
                        measurement_rows(m), magnitude(r.robust_sigma, m));
  else
    text += " (given)";
  text += "; reweighted from the plain least-squares estimate";
  if (r.plain) text += fmt::format(" (RMS {:.4g})", r.plain->rms_after);
  long discounted = 0;
  for (Eigen::Index i = 0; i < s.weights.size(); ++i) discounted += s.weights[i] < 1.0;
  text += fmt::format("; {} of {} measurements discounted (weight < 1)\n", discounted, s.weights.size());
  return text;
}

std::string diagnostics_text(const CalibrationResult& r) {
  const EstimationSummary& s = r.estimation;
  std::string text = fmt::format("condition number of the column-scaled identification Jacobian: {:.4g}\n",
                                 s.condition_number);
  if (s.covariance.size() == 0) return text;
  const Eigen::MatrixXd correlation = correlation_matrix(s.covariance);
  const std::vector<CorrelatedPair> pairs = strongest_correlations(correlation);
  if (pairs.empty()) return text;
  text += "most correlated parameters (|rho| > 0.9, at least the top five):\n";
  for (const CorrelatedPair& p : pairs)
    text += fmt::format("  {:<8} {:<8} {:+.4f}\n", r.parameters[static_cast<std::size_t>(p.first)].name,
                        r.parameters[static_cast<std::size_t>(p.second)].name, p.correlation);
  return text;
}

std::string residuals_text(const ResidualReport& report, Measurement m) {
  std::string text = fmt::format(
      "standardised residuals t = RMS over the coordinates of r / (sigma sqrt(1 - h)), sigma {}, leverage h from "
      "the Jacobian:\n  largest after calibration:",
      magnitude(report.sigma, m));
  for (long i : report.largest) {
    const MeasurementResidual& a = report.after[static_cast<std::size_t>(i)];
    text += fmt::format(" pose {} t = {:.3g} (|r| {})", report.pose_numbers[static_cast<std::size_t>(i)],
                        a.standardized_rms, magnitude(a.norm, m));
    if (i != report.largest.back()) text += ",";
  }
  text += "\n";
  if (report.rounding_level) {
    text += "  the residuals are at rounding level (noise-free data): no outlier test\n";
  } else if (report.outliers.empty()) {
    text += fmt::format("  no measurement beyond {:g} sigma\n", report.outlier_k);
  } else {
    text += fmt::format("  outliers beyond {:g} sigma ({} of {}):", report.outlier_k, report.outliers.size(),
                        report.after.size());
    for (long i : report.outliers) text += fmt::format(" pose {}", report.pose_numbers[static_cast<std::size_t>(i)]);
    text += "\n";
  }
  return text;
}

std::string likely_bad_text(const ModelValidation& calibrated, double sigma, double k) {
  const std::vector<std::size_t> beyond = validation_outliers(calibrated, sigma, k);
  if (beyond.empty()) return {};
  const std::string sigma_text = calibrated.has_orientation
                                     ? fmt::format("{:.4g} per coordinate, m and rad as the fit weighs them", sigma)
                                     : fmt::format("{:.4g} mm per coordinate", sigma * 1e3);
  std::string text =
      fmt::format("poses beyond {:g} sigma of the fit (sigma {}), likely bad measurements:", k, sigma_text);
  for (const std::size_t i : beyond) {
    text += fmt::format("{} pose {} ({:.4g} mm", i == beyond.front() ? "" : ",", calibrated.pose_numbers[i],
                        calibrated.position_error[i] * 1e3);
    if (calibrated.has_orientation)
      text += fmt::format(", {:.4g} deg", calibrated.orientation_error[i] * 180 / std::numbers::pi);
    text += ")";
  }
  std::vector<double> position, orientation;
  for (std::size_t i = 0; i < calibrated.position_error.size(); ++i) {
    if (std::find(beyond.begin(), beyond.end(), i) != beyond.end()) continue;
    position.push_back(calibrated.position_error[i]);
    if (calibrated.has_orientation) orientation.push_back(calibrated.orientation_error[i]);
  }
  if (!position.empty()) {
    text += fmt::format("; the other {}: RMS {:.4g} mm", position.size(), error_statistics(position).rms * 1e3);
    if (!orientation.empty())
      text += fmt::format(", {:.4g} deg", error_statistics(orientation).rms * 180 / std::numbers::pi);
  }
  return text;
}

}  // namespace kinsynth
