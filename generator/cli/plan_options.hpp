// The options of `kinsynth plan` and the model it plans for, shared by its
// two modes: per-axis readings with their product (paper 6.1-6.2), and N
// poses chosen from candidates (plan_poses.cpp).
#pragma once

#include <string>

#include "analysis/measurement.hpp"
#include "cli/model_argument.hpp"
#include "cli/rig_options.hpp"
#include "model/model.hpp"

namespace kinsynth::cli {

struct PlanOptions {
  ModelArgument model;
  RigArguments rig{.measure = "position"};
  SynthesisArguments synthesis;
  bool as_written = false, json = false;
  int per_axis = 4;
  std::string sigma = "0.2mm";
  int max_configurations = 20000;
  int poses = 0;
  std::string candidates;
  std::string criterion = "d";
  int max_sweeps = 50;
  std::string out;
  std::string report;  // --report DIR
  bool force = false;
  // With --poses and a relative rig: keep only candidates the rig can
  // measure (estimation/camera_view.hpp), the measuring frame at
  // --placement.
  std::string placement, field_of_view, max_tilt, distance;
  bool inverse_poses = false;
};

// What both modes work on: the model as planned for (synthesised unless
// --as-written), the rig, and the noise.
struct PlanSetting {
  Model model;
  MeasurementSpec spec;
  double sigma = 0;
};

void run_pose_plan(const PlanOptions& options, const PlanSetting& setting);

}  // namespace kinsynth::cli
