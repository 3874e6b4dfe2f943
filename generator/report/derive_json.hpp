// The closed-form information matrix as JSON, for `derive --json` (schema
// in docs/estimation.md): every expression as GiNaC prints it, which
// GiNaC's parser reads back.
#pragma once

#include <string>

#include "model/model.hpp"
#include "symbolic/information_matrix.hpp"

namespace kinsynth {

// {model, chain, measure, normalised, parameters, per_configuration:
// [{symbol, meaning}], lengths: [{symbol, nominal}], sums, jacobian,
// information, determinant, centred_determinant?, conditions: [{kind, text,
// latex}]}.
std::string derive_json(const Model& model, const std::string& measure, bool normalised,
                        const symbolic::DerivedInformation& d);

}  // namespace kinsynth
