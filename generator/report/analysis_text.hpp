// The analysis as a plain-text report: the rig, the rank with its evidence,
// the closed form side by side, the classes, groups and relations.
#pragma once

#include <string>

#include "analysis/identifiability.hpp"

namespace kinsynth {

std::string analysis_report_text(const IdentifiabilityAnalysis& analysis);

}  // namespace kinsynth
