// The paper's numbers for the reference robots: planar 2R rank 14 (section 4),
// PUMA-560 30 / 25 / 27 / 24 / 19 / 21 (sections 5.1, 5.4, 5.5), and every
// reference robot against the closed forms, stable over seeds and m.
#include <doctest/doctest.h>

#include <algorithm>

#include "analysis/identifiability.hpp"
#include "analysis_fixtures.hpp"

using namespace kinsynth;

namespace {

IdentifiabilityAnalysis analyze(const std::string& robot, MeasurementKind kind,
                                std::optional<Eigen::Vector3d> tool = std::nullopt, SamplingOptions sampling = {}) {
  AnalysisOptions options;
  options.sampling = sampling;
  return analyze_identifiability(testing::reference_robot(robot), {kind, tool}, options);
}

std::vector<std::string> group_names(const IdentifiabilityAnalysis& a, std::size_t g) {
  std::vector<std::string> out;
  for (Eigen::Index c : a.classification.groups[g]) out.push_back(a.column_name(c));
  return out;
}

bool contains(const std::vector<std::string>& set, const std::string& name) {
  return std::find(set.begin(), set.end(), name) != set.end();
}

const Eigen::Vector3d kOffAxisTool(0.05, 0.02, 0.1);

}  // namespace

TEST_CASE("planar 2R complete model, full pose: rank 14, no non-identifiable parameter, the paper's groups") {
  const IdentifiabilityAnalysis a = analyze("planar2r", MeasurementKind::Pose);
  CHECK(a.model_column_count() == 20);
  CHECK(a.rank() == 14);
  CHECK(a.decision.gap > 1e10);
  CHECK(std::count(a.classification.class_of_column.begin(), a.classification.class_of_column.end(),
                   ParameterClass::NonIdentifiable) == 0);
  // The translations along the parallel z axes are one column: {Tz0 Tz1 Tz2}.
  bool tz_group = false, rotation_group = false;
  for (std::size_t g = 0; g < a.classification.groups.size(); ++g) {
    const auto names = group_names(a, g);
    if (names == std::vector<std::string>{"Tz0", "Tz1", "Tz2"}) tz_group = true;
    // Rotations about parallel axes and the joint offsets, coupled through the
    // link translations perpendicular to the links (paper: Rz0, dq1, Ty1, Rz1,
    // dq2, Ty2, Rz2).
    if (contains(names, "Rz0") && contains(names, "dq1") && contains(names, "dq2") && contains(names, "Rz1") &&
        contains(names, "Rz2") && contains(names, "Ty1") && contains(names, "Ty2"))
      rotation_group = true;
  }
  CHECK(tz_group);
  CHECK(rotation_group);
}

TEST_CASE("PUMA-560 complete model: the paper's counts for every rig") {
  CHECK(analyze("puma560", MeasurementKind::Pose).rank() == 30);
  // The file's tool point (0, 0, 0.1) lies on axis 6: s = 1.
  const IdentifiabilityAnalysis on_axis = analyze("puma560", MeasurementKind::Position);
  CHECK(on_axis.rank() == 25);
  CHECK(on_axis.formula.singular == 1);
  CHECK(analyze("puma560", MeasurementKind::Position, kOffAxisTool).rank() == 27);
  const IdentifiabilityAnalysis relative = analyze("puma560", MeasurementKind::RelativePose);
  CHECK(relative.rank() == 24);
  CHECK(relative.frame_rank == 6);
  CHECK(relative.rank_with_frame == 30);
  CHECK(analyze("puma560", MeasurementKind::RelativePosition).rank() == 19);
  CHECK(analyze("puma560", MeasurementKind::RelativePosition, kOffAxisTool).rank() == 21);
}

TEST_CASE("every reference robot under every rig: rank equals the closed form, decisively") {
  for (const std::string robot : {"planar2r", "scara", "puma560", "stanford", "arm7"}) {
    for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position, MeasurementKind::RelativePose,
                                 MeasurementKind::RelativePosition}) {
      for (const auto& tool : {std::optional<Eigen::Vector3d>{}, std::optional<Eigen::Vector3d>{kOffAxisTool}}) {
        CAPTURE(robot);
        CAPTURE(measurement_name(kind));
        CAPTURE(tool.has_value());
        const IdentifiabilityAnalysis a = analyze(robot, kind, tool);
        CHECK(a.rank() == a.formula.value);
        CHECK(a.formula_agrees);
        CHECK(a.decision.decisive());
        CHECK(a.warnings.empty());
      }
    }
  }
}

TEST_CASE("the ranks do not depend on the seed or the sample count") {
  for (const SamplingOptions sampling : {SamplingOptions{100, 2}, SamplingOptions{300, 99}, SamplingOptions{1500, 5}}) {
    CAPTURE(sampling.samples);
    CHECK(analyze("puma560", MeasurementKind::Pose, std::nullopt, sampling).rank() == 30);
    CHECK(analyze("puma560", MeasurementKind::Position, std::nullopt, sampling).rank() == 25);
    CHECK(analyze("puma560", MeasurementKind::RelativePosition, kOffAxisTool, sampling).rank() == 21);
    CHECK(analyze("planar2r", MeasurementKind::Pose, std::nullopt, sampling).rank() == 14);
  }
}
