// The analysis as a plain-text report: the rig, the rank with its evidence,
// the closed form side by side, the classes, groups and relations.
#pragma once

#include <string>

#include "analysis/identifiability.hpp"

namespace kinsynth {

std::string analysis_report_text(const IdentifiabilityAnalysis& analysis);

// The rank decision's evidence in one line: the threshold, sigma_r,
// sigma_{r+1} and their gap, and whether the gap is decisive.
std::string rank_evidence_text(const RankDecision& decision);

// The closed-form count beside the rank, and whether they agree.
std::string closed_form_text(const IdentifiabilityAnalysis& analysis);

}  // namespace kinsynth
