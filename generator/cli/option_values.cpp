#include "cli/option_values.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>

#include "cli/command_error.hpp"
#include "cli/quantity_list.hpp"
#include "parse/units.hpp"

namespace kinsynth::cli {

double parse_single_quantity(const std::string& text, Motion dimension, const std::string& option) {
  const auto values = parse_quantity_list(text, option);
  if (values.size() != 1) throw CommandError(option + ": one value expected, got '" + text + "'", {.option = option, .value = text});
  if (values[0].dimension && *values[0].dimension != dimension)
    throw CommandError(
        option + ": " + std::string(dimension_name(dimension)) + " expected (units " + std::string(unit_names(dimension)) + ")",
        {.option = option, .value = text});
  if (values[0].value < 0) throw CommandError(option + ": must not be negative", {.option = option, .value = text});
  return values[0].value * values[0].to_si;
}

std::pair<double, double> parse_interval(const std::string& text, Motion dimension, const std::string& option) {
  const auto values = parse_quantity_list(text, option);
  if (values.size() != 2) throw CommandError(option + ": two values lo,hi expected, got '" + text + "'");
  double bound[2];
  for (int i = 0; i < 2; ++i) {
    if (values[static_cast<std::size_t>(i)].dimension && *values[static_cast<std::size_t>(i)].dimension != dimension)
      throw CommandError(option + ": " + std::string(dimension_name(dimension)) + " expected (units " +
                         std::string(unit_names(dimension)) + "), got '" + text + "'");
    bound[i] = values[static_cast<std::size_t>(i)].value * values[static_cast<std::size_t>(i)].to_si;
  }
  if (!(bound[0] < bound[1])) throw CommandError(option + ": the lower end must be below the upper one, got '" + text + "'");
  return {bound[0], bound[1]};
}

CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || text[0] == '-' || text[0] == '+' || ec != std::errc() || end != text.data() + text.size())
          return "must be a non-negative integer of at most 20 digits, got '" + text + "'";
        return {};
      },
      "INTEGER >= 0");
}

CLI::Validator integer_in(long long lowest, long long highest) {
  const std::string range = std::to_string(lowest) + " to " + std::to_string(highest);
  return CLI::Validator(
      [lowest, highest, range](std::string& text) -> std::string {
        long long value = 0;
        const char* first = text.data() + (text.starts_with('-') ? 1 : 0);
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool digits_only = first != text.data() + text.size() && std::isdigit(static_cast<unsigned char>(*first));
        if (!digits_only || ec != std::errc() || end != text.data() + text.size() || value < lowest || value > highest)
          return "must be an integer from " + range + ", got '" + text + "'";
        return {};
      },
      "INTEGER in " + range);
}

Measurement parse_pose_or_position(const std::string& text, const std::string& option) {
  if (text == "position") return Measurement::Position;
  if (text == "pose") return Measurement::Pose;
  throw CommandError(option + ": unknown measurement '" + text + "' (expected position or pose)",
                     {.option = option, .value = text});
}

}  // namespace kinsynth::cli
