#include "cli/placement_text.hpp"

#include <numbers>

#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/quantity_list.hpp"
#include "model/notation.hpp"

namespace kinsynth::cli {

BlockValues parse_placement(const std::string& text, const std::string& option) {
  const std::vector<QuantityText> values = parse_quantity_list(text, option);
  if (values.size() != 6)
    throw CommandError(fmt::format("{}: six values x,y,z,rx,ry,rz expected, got {} in '{}'", option, values.size(), text));
  int with_unit = 0;
  for (const QuantityText& v : values) with_unit += v.dimension.has_value();
  if (with_unit != 0 && with_unit != 6)
    throw CommandError(fmt::format("{}: give every value its unit (e.g. 100mm,0mm,2m,0deg,0deg,145deg) or none "
                                   "(metres and radians); '{}' mixes them",
                                   option, text));
  BlockValues out{};
  for (std::size_t k = 0; k < 6; ++k) {
    const Motion expected = k < 3 ? Motion::Translation : Motion::Rotation;
    if (values[k].dimension && *values[k].dimension != expected)
      throw CommandError(fmt::format("{}: value {} must be {} (x,y,z are lengths, rx,ry,rz angles; a unit at the end of the list applies to every value)", option, k + 1,
                                     expected == Motion::Translation ? "a length" : "an angle"));
    out[k] = values[k].value * values[k].to_si;
  }
  return out;
}

std::string format_placement(const BlockValues& v) {
  return fmt::format("{}mm, {}mm, {}mm, {}deg, {}deg, {}deg", format_number(v[0] * 1e3), format_number(v[1] * 1e3),
                     format_number(v[2] * 1e3), format_number(v[3] * 180 / std::numbers::pi),
                     format_number(v[4] * 180 / std::numbers::pi), format_number(v[5] * 180 / std::numbers::pi));
}

}  // namespace kinsynth::cli
