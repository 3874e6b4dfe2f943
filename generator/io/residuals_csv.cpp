#include "io/residuals_csv.hpp"

#include <algorithm>

#include "model/notation.hpp"

namespace kinsynth {

namespace {

void append_phase(std::string& out, const MeasurementResidual& r) {
  for (Eigen::Index j = 0; j < r.residual.size(); ++j) out += ", " + format_number(r.residual[j]);
  out += ", " + format_number(r.norm);
  for (Eigen::Index j = 0; j < r.standardized.size(); ++j) out += ", " + format_number(r.standardized[j]);
  out += ", " + format_number(r.standardized_rms);
}

}  // namespace

std::string format_residuals_csv(const Model& robot, Measurement m, const Observations& obs,
                                 const ResidualReport& report) {
  const std::vector<std::string> coordinates =
      m == Measurement::Pose ? std::vector<std::string>{"x", "y", "z", "rx", "ry", "rz"}
                             : std::vector<std::string>{"x", "y", "z"};
  std::string out = "# residuals measured - model in metres and radians; standardised by sigma " +
                    format_number(report.sigma) + "; outlier beyond " + format_number(report.outlier_k) + "\npose";
  for (const Joint& j : robot.joints) out += ", " + j.variable;
  out += ", weight";
  for (const char* phase : {"before", "after"}) {
    for (const std::string& c : coordinates) out += std::string(", ") + phase + "_" + c;
    out += std::string(", ") + phase + "_norm";
    for (const std::string& c : coordinates) out += std::string(", ") + phase + "_t_" + c;
    out += std::string(", ") + phase + "_t";
  }
  out += ", outlier\n";
  for (std::size_t i = 0; i < report.after.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    out += std::to_string(pose_number(obs, c));
    for (Eigen::Index j = 0; j < obs.configurations.rows(); ++j) out += ", " + format_number(obs.configurations(j, c));
    out += ", " + format_number(report.after[i].weight);
    append_phase(out, report.before[i]);
    append_phase(out, report.after[i]);
    const bool outlier = std::find(report.outliers.begin(), report.outliers.end(), static_cast<long>(i)) != report.outliers.end();
    out += outlier ? ", 1\n" : ", 0\n";
  }
  return out;
}

}  // namespace kinsynth
