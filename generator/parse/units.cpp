#include "parse/units.hpp"

#include <numbers>

namespace kinsynth {

std::optional<Unit> find_unit(std::string_view word) {
  if (word == "m") return Unit{Motion::Translation, 1.0};
  if (word == "cm") return Unit{Motion::Translation, 0.01};
  if (word == "mm") return Unit{Motion::Translation, 0.001};
  if (word == "rad") return Unit{Motion::Rotation, 1.0};
  if (word == "deg") return Unit{Motion::Rotation, std::numbers::pi / 180.0};
  return std::nullopt;
}

std::string_view unit_names(Motion dimension) {
  return dimension == Motion::Translation ? "m, cm, mm" : "rad, deg";
}

std::string_view dimension_name(Motion dimension) {
  return dimension == Motion::Translation ? "length" : "angle";
}

}  // namespace kinsynth
