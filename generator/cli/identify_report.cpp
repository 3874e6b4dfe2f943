#include "cli/identify_report.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/output_file.hpp"
#include "kinematics/jacobian.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {

void write_identify_report(const std::string& dir, const std::string& title, const CalibrationResult& result,
                           const Observations& obs, const std::string& summary, std::ostream& note) {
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

  // Position residual of every pose with the nominal and the calibrated values.
  const Eigen::VectorXd nominal = model.nominal_parameters();
  std::string residuals;
  double before = 0, after = 0;
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    const Eigen::Vector3d g = obs.measured.col(i).head<3>();
    const double b = (measured_pose(model, obs.configurations.col(i), nominal).position - g).norm();
    const double a = (measured_pose(model, obs.configurations.col(i), s.parameters).position - g).norm();
    before = std::max(before, b);
    after = std::max(after, a);
    residuals += fmt::format("{} {} {}\n", pose_number(obs, i), report_number(b * 1e3), report_number(a * 1e3));
  }
  r.heading("Residuals");
  r.paragraph(fmt::format("Largest tool-point residual: {:.4g} mm before, {:.4g} mm after calibration.", before * 1e3,
                          after * 1e3));
  r.figure({"residuals", "Tool-point position residual of every pose before (nominal) and after calibration, mm, log scale.",
            residuals,
            "set grid\nset logscale y\nset xlabel 'pose'\nset ylabel 'residual (mm)'\n"
            "plot 'residuals.dat' using 1:2 with impulses lw 2 title 'before', '' using 1:3 with points pt 7 ps 0.5 "
            "title 'after'\n"});
  write_report_directory(r, dir, note);
}

}  // namespace kinsynth::cli
