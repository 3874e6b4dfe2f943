// Units of the model language: lengths default to metres, angles to radians.
#pragma once

#include <optional>
#include <string_view>

#include "model/model.hpp"

namespace kinsynth {

struct Unit {
  Motion dimension;  // Translation = length, Rotation = angle
  double to_si;      // factor to metres or radians
};

// nullopt for a word that is not a unit.
std::optional<Unit> find_unit(std::string_view word);
// "m, cm, mm" or "rad, deg", for error messages.
std::string_view unit_names(Motion dimension);
std::string_view dimension_name(Motion dimension);

}  // namespace kinsynth
