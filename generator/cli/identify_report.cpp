#include "cli/identify_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/output_file.hpp"
#include "cli/validation_html.hpp"
#include "estimation/validation.hpp"
#include "report/calibration_text.hpp"
#include "kinematics/jacobian.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {

void write_identify_report(const std::string& dir, const std::string& title, const CalibrationResult& result,
                           const Observations& obs, const ResidualReport& residual_report,
                           const std::vector<ValidationRecord>& validations, const std::string& summary,
                           std::ostream& note) {
  const Model& model = result.fitted;
  const EstimationSummary& s = result.estimation;
  const Eigen::MatrixXd& cov = s.covariance;
  HtmlReport r(title);
  r.paragraph(fmt::format("{} {} measurements, {} estimated parameters. {}", obs.configurations.cols(),
                          measurement_name(result.kind), s.estimated.size(), s.message));
  if (!summary.empty()) r.paragraph(summary);
  // Warnings first: they say whether the numbers below can be trusted.
  if (!result.warnings.empty()) {
    r.heading("Warnings");
    for (const std::string& w : result.warnings) r.paragraph(w);
  }
  // Values in mm or deg, as the text output gives them (a nominal angle of pi
  // reads -180 deg, not -3141.59 mrad); changes and standard deviations in mm
  // or mrad, as the figure plots them (lengths and angles of one size for an
  // arm of a metre).
  ReportTable t{{"parameter", "nominal", "estimate", "change", "std dev"}, {}};
  std::string bars;
  for (std::size_t c = 0; c < s.estimated.size(); ++c) {
    const Parameter& p = model.parameters[s.estimated[c]];
    const bool length = p.motion.motion == Motion::Translation;
    const double value_scale = length ? 1e3 : 180.0 / std::numbers::pi;
    const char* value_unit = length ? " mm" : " deg";
    const double change_scale = 1e3;
    const char* change_unit = length ? " mm" : " mrad";
    const double est = s.parameters[static_cast<Eigen::Index>(s.estimated[c])];
    const double sd = std::sqrt(cov(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(c)));
    t.rows.push_back({p.name, report_number(p.nominal * value_scale) + value_unit,
                      report_number(est * value_scale) + value_unit,
                      report_number((est - p.nominal) * change_scale) + change_unit,
                      report_number(sd * change_scale) + change_unit});
    bars += fmt::format("{} {} {} {}\n", c, p.name, report_number((est - p.nominal) * change_scale),
                        report_number(2 * sd * change_scale));
  }
  r.heading("Estimates");
  r.table(t);
  r.figure({"estimates", "Change of every parameter from nominal (mm or mrad) with error bars of two standard deviations.",
            bars,
            // A free column on either side and 5 % above and below, so that no
            // point or error bar sits on the frame.
            fmt::format("set grid\nset xtics rotate by -60\nset ylabel 'estimate - nominal (mm or mrad)'\nset key off\n"
                        "set xrange [-1:{}]\nset offsets 0, 0, graph 0.05, graph 0.05\n"
                        "plot 'estimates.dat' using 1:3:4:xtic(2) with yerrorbars pt 7\n",
                        s.estimated.size())});

  // The residual of every pose with the nominal and the calibrated values:
  // the tool point's distance and, for pose data, the angle between the
  // measured and the modelled end frames.
  const bool pose_data = observed_quantity(result.kind) == Measurement::Pose;
  const Eigen::VectorXd nominal = model.nominal_parameters();
  std::string positions, angles;
  double before = 0, after = 0, angle_before = 0, angle_after = 0;
  const double deg = 180.0 / std::numbers::pi;
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    const MeasuredPose b = measured_pose(model, obs.configurations.col(i), nominal);
    const MeasuredPose a = measured_pose(model, obs.configurations.col(i), s.parameters);
    const Eigen::Vector3d g = obs.measured.col(i).head<3>();
    before = std::max(before, (b.position - g).norm());
    after = std::max(after, (a.position - g).norm());
    positions += fmt::format("{} {} {}\n", pose_number(obs, i), report_number((b.position - g).norm() * 1e3),
                             report_number((a.position - g).norm() * 1e3));
    if (pose_data) {
      const double angle_b = orientation_error(obs.measured.col(i).tail<3>(), b.rotation);
      const double angle_a = orientation_error(obs.measured.col(i).tail<3>(), a.rotation);
      angle_before = std::max(angle_before, angle_b);
      angle_after = std::max(angle_after, angle_a);
      angles += fmt::format("{} {} {}\n", pose_number(obs, i), report_number(angle_b * deg),
                            report_number(angle_a * deg));
    }
  }
  r.heading("Residuals");
  std::string largest = fmt::format("Largest tool-point residual: {:.4g} mm before, {:.4g} mm after calibration.",
                                    before * 1e3, after * 1e3);
  if (pose_data)
    largest += fmt::format(" Largest orientation residual: {:.4g} deg before, {:.4g} deg after.", angle_before * deg,
                           angle_after * deg);
  r.paragraph(largest);
  if (residual_report.rounding_level) {
    r.paragraph("The residuals are at rounding level (noise-free data): no outlier test.");
  } else if (residual_report.outliers.empty()) {
    r.paragraph(fmt::format("No measurement beyond {:g} sigma of the fit.", residual_report.outlier_k));
  } else {
    std::string named;
    for (const long i : residual_report.outliers)
      named += fmt::format("{}pose {}", named.empty() ? "" : ", ",
                           residual_report.pose_numbers[static_cast<std::size_t>(i)]);
    r.paragraph(fmt::format("Outliers beyond {:g} sigma of the fit ({} of {}), largest first: {}.",
                            residual_report.outlier_k, residual_report.outliers.size(), residual_report.after.size(),
                            named));
  }
  const char* plot_script =
      "set grid\nset logscale y\nset offsets 1, 1, 0, 0\nset xlabel 'pose'\nset ylabel '{}'\n"
      "plot '{}.dat' using 1:2 with impulses lw 2 title 'before', '' using 1:3 with points pt 7 ps 0.5 "
      "title 'after'\n";
  r.figure({"residuals", "Tool-point position residual of every pose before (nominal) and after calibration, mm, log scale.",
            positions, fmt::format(fmt::runtime(plot_script), "residual (mm)", "residuals")});
  if (pose_data)
    r.figure({"orientation_residuals",
              "Orientation residual (angle between measured and modelled end frames) of every pose before (nominal) "
              "and after calibration, deg, log scale.",
              angles, fmt::format(fmt::runtime(plot_script), "residual (deg)", "orientation_residuals")});

  // The validations on data the fit did not see.
  for (std::size_t k = 0; k < validations.size(); ++k) {
    const ValidationRecord& v = validations[k];
    r.heading("Validation: " + v.data);
    add_validation_sections(r, {{"nominal", v.nominal}, {"calibrated", v.calibrated}}, fmt::format("validation{}_", k + 1));
    const std::string bad = likely_bad_text(v.calibrated, outlier_sigma(residual_report), residual_report.outlier_k);
    r.paragraph(bad.empty() ? fmt::format("No validation pose beyond {:g} sigma of the fit.", residual_report.outlier_k)
                            : "Validation " + bad + ".");
  }
  write_report_directory(r, dir, note);
}

}  // namespace kinsynth::cli
