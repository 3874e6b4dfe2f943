// Validations as JSON (SI units: metres, radians), for `validate --json`
// and the validation records of `identify --json`.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "estimation/validation.hpp"
#include "report/json_writer.hpp"

namespace kinsynth {

// `"name": {position: {mean, rms, max, worst_pose}, orientation: ...}` and,
// with `per_pose`, the errors of every pose.
void write_validation(JsonWriter& j, const char* name, const ModelValidation& v, bool per_pose = false);

// The document of `kinsynth validate --json`: {data, poses, models: [{name,
// position, orientation?, position_errors, orientation_errors?,
// placement?}]} (docs/estimation.md).
std::string validation_json(const std::string& data_file,
                            const std::vector<std::pair<std::string, ModelValidation>>& models);

}  // namespace kinsynth
