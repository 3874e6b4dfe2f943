// The analysis as an HTML report with plots (kinsynth analyze --report DIR):
// the singular values on a log scale with the rank threshold, the rank
// decision, the classification, the groups and their relations; its JSON
// twin is the analysis JSON (analysis_json.hpp).
#pragma once

#include <string>

#include "analysis/identifiability.hpp"
#include "report/html_report.hpp"

namespace kinsynth {

HtmlReport analysis_html_report(const IdentifiabilityAnalysis& analysis, std::string title);

}  // namespace kinsynth
