// A pose plan as JSON (SI units: metres, radians), for `plan --poses N
// --json` (schema in docs/estimation.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimation/plan_quality.hpp"
#include "estimation/pose_selection.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct PlanDocument {
  const Model* model = nullptr;         // the model planned for
  std::string measurement, criterion;   // "relative-position", "d"
  double sigma = 0;                     // the noise the sigmas are predicted for
  long candidates = 0;
  const PoseSelection* selection = nullptr;
  const Eigen::MatrixXd* configurations = nullptr;  // the chosen poses, dof x N
  // "chosen", "random", "product": each plan's quality.
  std::vector<std::pair<std::string, const PlanQuality*>> plans;
};

std::string plan_json(const PlanDocument& d);

}  // namespace kinsynth
