// The analysis as one JSON object (fields in docs/analysis.md).
#pragma once

#include <string>

#include "analysis/identifiability.hpp"

namespace kinsynth {

std::string analysis_report_json(const IdentifiabilityAnalysis& analysis);

}  // namespace kinsynth
