// Turns a decision "keep or drop" per parameter of a complete model into the
// reduced model, following the paper's rules for what dropping means.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace kinsynth {

// Why one parameter of the complete model is not identified by the reduced one.
struct Elimination {
  std::size_t parameter = 0;  // index into the complete model's parameters
  std::string reason;
};

struct EliminatedParameter {
  std::string name;
  ParameterRole role = ParameterRole::Link;
  Motion dimension = Motion::Translation;  // length or angle
  double nominal = 0.0;
  // Fixed (the degree mark) rather than removed: joint offsets are never
  // removed, and a term with a nominal value keeps it and loses only its error.
  bool fixed_at_nominal = false;
  std::string reason;
};

// The complete model without the eliminated parameters: a dropped parameter
// with zero nominal value leaves the chain, a dropped joint offset or a
// dropped parameter with a nominal value stays fixed at nominal. Kept
// parameters are free. Forward kinematics at nominal values is unchanged.
Model build_reduced_model(const Model& complete, const std::vector<Elimination>& eliminations);

// The eliminations as the report lists them, in chain order.
std::vector<EliminatedParameter> describe_eliminations(const Model& complete,
                                                       const std::vector<Elimination>& eliminations);

}  // namespace kinsynth
