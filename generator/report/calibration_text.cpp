#include "report/calibration_text.hpp"

#include <cmath>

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

}  // namespace kinsynth
