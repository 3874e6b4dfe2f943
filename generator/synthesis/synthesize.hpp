// Model synthesis (paper section 4): from any nominal model to a complete,
// irreducible calibration model for a given measuring rig.
#pragma once

#include <string>
#include <vector>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/measurement.hpp"
#include "model/model.hpp"
#include "synthesis/rank_proof.hpp"
#include "synthesis/reduced_model.hpp"

namespace kinsynth {

enum class SynthesisMethod { Rules, Columns };

struct SynthesisOptions {
  SynthesisMethod method = SynthesisMethod::Rules;
  std::string strategy = "L";  // columns method only (column_strategy.hpp)
  SamplingOptions sampling;
  // Rules method: when the rules do not apply (oblique axes, a tool block
  // without the rotation they would drop) or their reduction fails its rank
  // proof, synthesise by columns (with `strategy`) instead and say why in
  // SynthesisResult::fallback_reason; false: throw the rules' error.
  bool fall_back_to_columns = true;
};

struct SynthesisResult {
  Model complete;  // the paper's eq. (5) for the nominal model
  SynthesisMethod method_used = SynthesisMethod::Rules;
  std::string fallback_reason;  // why the rules gave way to the columns method; empty when they did not
  std::string tool_point_note;  // a tool point taken to be on the last axis (kinematics/resolution.hpp)
  Model reduced;   // complete and irreducible for the rig
  std::vector<EliminatedParameter> eliminated;  // in chain order, with reasons
  RankProof proof;
  // Columns method: the strategy as applied (the implied J included).
  std::string strategy_applied;
  // Rules method: eliminations the rules do not reach and the numeric
  // selection found (paper 5.4, tool point on the last axis); 0 otherwise.
  int numerically_completed = 0;
  // Evidence of the numeric selection (columns method, and the rules' guard):
  // the smallest residual of a kept unit-scaled column and the largest of a
  // rejected one (0 when none was rejected).
  double smallest_kept_residual = 0.0;
  double largest_rejected_residual = 0.0;
};

// Throws SynthesisError (rules on oblique axes, bad strategy, a reduction
// whose rank proof fails) or InputError (sampling).
SynthesisResult synthesize(const Model& nominal, const MeasurementSpec& measurement,
                           const SynthesisOptions& options);

std::string_view method_name(SynthesisMethod m);

}  // namespace kinsynth
