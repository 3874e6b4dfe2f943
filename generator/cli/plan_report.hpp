// The parts of `kinsynth plan --report DIR` that both plan modes share: two
// plans compared by the singular values of their identification Jacobians
// (log scale, with the rank threshold) and by the predicted standard
// deviation of every parameter (eq. 28).
#pragma once

#include <string>

#include "estimation/plan_quality.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {

struct NamedPlan {
  std::string name;  // "chosen", "D-optimal", ...
  const PlanQuality& quality;
};

// Adds the "Singular values" and "Predicted accuracy" sections.
void add_plan_comparison(HtmlReport& report, const NamedPlan& first, const NamedPlan& second, double sigma);

}  // namespace kinsynth::cli
