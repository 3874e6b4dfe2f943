#include "cli/validation_html.hpp"

#include <numbers>

#include <fmt/format.h>

#include "cli/output_file.hpp"

namespace kinsynth::cli {
namespace {

// One figure of a per-pose error (mm or deg) of every model, log scale:
// the models in the order given, the first as impulses (the nominal model
// when there are two), the others as points.
ReportFigure per_pose_figure(const std::string& name, const std::string& caption, const std::string& unit,
                             const std::vector<NamedValidation>& models, bool orientation) {
  const double scale = orientation ? 180.0 / std::numbers::pi : 1e3;
  std::string data;
  const long poses = models.front().validation.poses;
  for (long i = 0; i < poses; ++i) {
    data += std::to_string(models.front().validation.pose_numbers[static_cast<std::size_t>(i)]);
    for (const NamedValidation& m : models) {
      const std::vector<double>& e = orientation ? m.validation.orientation_error : m.validation.position_error;
      data += " " + report_number(e[static_cast<std::size_t>(i)] * scale);
    }
    data += "\n";
  }
  std::string plot = "set grid\nset logscale y\nset offsets 1, 1, 0, 0\nset xlabel 'pose'\nset ylabel '" + unit + "'\nplot ";
  for (std::size_t k = 0; k < models.size(); ++k) {
    plot += fmt::format("{}'{}.dat' using 1:{} with {} title '{}'", k == 0 ? "" : ", ", name, k + 2,
                        k == 0 && models.size() > 1 ? "impulses lw 2" : "points pt 7 ps 0.5", models[k].name);
  }
  return {name, caption, data, plot + "\n"};
}

}  // namespace

void add_validation_sections(HtmlReport& r, const std::vector<NamedValidation>& models, const std::string& figure_prefix) {
  const ModelValidation& first = models.front().validation;
  const bool before_after = models.size() > 1;
  const double deg = 180.0 / std::numbers::pi;
  ReportTable t{{"model", "mean mm", "RMS mm", "max mm", "worst pose"}, {}};
  if (first.has_orientation) t.header.insert(t.header.end(), {"mean deg", "RMS deg", "max deg", "worst pose"});
  for (const NamedValidation& m : models) {
    const ModelValidation& v = m.validation;
    std::vector<std::string> row{m.name, report_number(v.position.mean * 1e3), report_number(v.position.rms * 1e3),
                                 report_number(v.position.max * 1e3),
                                 std::to_string(v.pose_numbers[static_cast<std::size_t>(v.position.worst)])};
    if (v.has_orientation)
      row.insert(row.end(), {report_number(v.orientation.mean * deg), report_number(v.orientation.rms * deg),
                             report_number(v.orientation.max * deg),
                             std::to_string(v.pose_numbers[static_cast<std::size_t>(v.orientation.worst)])});
    t.rows.push_back(row);
  }
  r.table(t);
  r.figure(per_pose_figure(figure_prefix + "position_error",
                           before_after ? "Tool-point position error of every pose before (nominal) and after "
                                          "calibration, mm, log scale."
                                        : "Tool-point position error of every pose, mm, log scale.",
                           "position error (mm)", models, false));
  if (first.has_orientation)
    r.figure(per_pose_figure(figure_prefix + "orientation_error",
                             "Orientation error (angle between measured and modelled end frames) of every pose, deg, "
                             "log scale.",
                             "orientation error (deg)", models, true));
}

void write_validation_report(const std::string& dir, const std::string& title,
                             const std::vector<NamedValidation>& models) {
  HtmlReport r(title);
  r.paragraph(fmt::format("{} poses. {}", models.front().validation.poses,
                          models.size() > 1 ? "Errors of the nominal model (before calibration) and of the calibrated "
                                              "one (after) on the same measurements."
                                            : "Errors of the model on the measurements."));
  r.heading("Errors");
  add_validation_sections(r, models, "");
  write_report_directory(r, dir);
}

}  // namespace kinsynth::cli
