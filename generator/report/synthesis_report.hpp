// The report of `kinsynth synthesize`: the reduced model in the paper's
// notation, what was eliminated and why, and the rank proof; as a model file
// whose report lines are comments, or as JSON.
#pragma once

#include <string>

#include "analysis/measurement.hpp"
#include "synthesis/synthesize.hpp"

namespace kinsynth {

std::string synthesis_text_report(const SynthesisResult& result, const MeasurementSpec& measurement,
                                  const SynthesisOptions& options);
std::string synthesis_json_report(const SynthesisResult& result, const MeasurementSpec& measurement,
                                  const SynthesisOptions& options);

// "12 parameters = rank 12 of the reduced model = rank 12 of the complete model (...)".
std::string proof_line(const RankProof& proof);

}  // namespace kinsynth
