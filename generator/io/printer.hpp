// Writes a Model in the model language; parse_model(print_model(m)) == m.
#pragma once

#include <string>

#include "model/model.hpp"

namespace kinsynth {

// A complete model file: robot, chain, nominal values that are not zero,
// joint limits and the tool point. Numbers are written in the shortest form
// that reads back to the same double (format_number of model/notation.hpp).
std::string print_model(const Model& model);

}  // namespace kinsynth
