// Resolves a MODEL argument: a model file, or the name of a built-in
// reference robot when no such file exists.
#pragma once

#include <string>

#include "model/model.hpp"

namespace kinsynth::cli {

// Throws ParseError (bad model text) or CommandError (nothing by that name).
Model load_model_argument(const std::string& argument);

}  // namespace kinsynth::cli
