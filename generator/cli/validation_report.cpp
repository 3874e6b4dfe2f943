#include "cli/validation_report.hpp"

#include <numbers>

#include <fmt/format.h>

namespace kinsynth::cli {

std::string validation_report(const std::vector<NamedValidation>& models, bool per_pose) {
  if (models.empty()) return {};
  const ModelValidation& first = models.front().validation;
  const double deg = 180.0 / std::numbers::pi;
  std::string out = fmt::format("validation over {} poses:\n{:<12} {:>12} {:>12} {:>12} {:>8}", first.poses, "model",
                                "mean mm", "RMS mm", "max mm", "worst");
  if (first.has_orientation) out += fmt::format(" {:>12} {:>12} {:>12}", "mean deg", "RMS deg", "max deg");
  out += "\n";
  for (const NamedValidation& m : models) {
    const ModelValidation& v = m.validation;
    out += fmt::format("{:<12} {:>12.5f} {:>12.5f} {:>12.5f} {:>8}", m.name, v.position.mean * 1e3,
                       v.position.rms * 1e3, v.position.max * 1e3, v.pose_numbers[static_cast<std::size_t>(v.position.worst)]);
    if (v.has_orientation)
      out += fmt::format(" {:>12.5f} {:>12.5f} {:>12.5f}", v.orientation.mean * deg, v.orientation.rms * deg,
                         v.orientation.max * deg);
    out += "\n";
  }
  if (!per_pose) return out;
  out += fmt::format("{:>6}", "pose");
  for (const NamedValidation& m : models) {
    out += fmt::format(" {:>16}", m.name + " mm");
    if (first.has_orientation) out += fmt::format(" {:>16}", m.name + " deg");
  }
  out += "\n";
  for (long i = 0; i < first.poses; ++i) {
    out += fmt::format("{:>6}", first.pose_numbers[static_cast<std::size_t>(i)]);
    for (const NamedValidation& m : models) {
      const auto k = static_cast<std::size_t>(i);
      out += fmt::format(" {:>16.5f}", m.validation.position_error[k] * 1e3);
      if (first.has_orientation) out += fmt::format(" {:>16.5f}", m.validation.orientation_error[k] * deg);
    }
    out += "\n";
  }
  return out;
}

}  // namespace kinsynth::cli
