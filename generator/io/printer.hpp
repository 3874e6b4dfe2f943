// Writes a Model in the model language; parse_model(print_model(m)) == m.
#pragma once

#include <string>

#include "model/model.hpp"

namespace kinsynth {

// The chain in the paper's notation on one line: consecutive parameters of
// one block as "[Tx Ty]_1", joints as "Rz(q1)", fixed terms with "°".
std::string format_chain(const Model& model);

// A complete model file: robot, chain, nominal values that are not zero,
// joint limits and the tool point. Numbers are written in the shortest form
// that reads back to the same double.
std::string print_model(const Model& model);

// Shortest round-trip decimal form of a double.
std::string format_number(double v);

}  // namespace kinsynth
