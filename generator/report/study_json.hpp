// The paper's simulation studies as JSON (SI units: metres, radians), for
// `study fig1|fig2 --json` (schema in docs/studies.md).
#pragma once

#include <string>
#include <vector>

#include "estimation/studies.hpp"

namespace kinsynth {

// {study: "fig1", runs, seed, sigma, radius, range, stroke, rows: [{n,
// revolute_known, revolute_proposed, revolute_known_sim, ...}]}.
std::string axis_study_json(const AxisStudyOptions& options, const std::vector<AxisStudyRow>& rows);

// {study: "fig2", runs, seed, sigma, offset, parameters: [{name, robot,
// predicted_known, predicted_proposed, rms_known, rms_proposed,
// rms_known_offset, rms_proposed_offset}], largest_robot_change,
// base_change}.
std::string scara_study_json(const ScaraStudyOptions& options, const ScaraStudy& study);

}  // namespace kinsynth
