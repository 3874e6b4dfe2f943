#include "cli/data_options.hpp"

#include <algorithm>

#include "cli/command_error.hpp"
#include "cli/quantity_list.hpp"
#include "parse/parse_error.hpp"

namespace kinsynth::cli {

void bind_data_format_options(CommandBuilder& command, DataFormatArguments& args) {
  command.bind({{"--units", &args.units}, {"--columns", &args.columns}, {"--inverse-poses", &args.inverse_poses}});
}

MeasurementFormat measurement_format(const DataFormatArguments& args) {
  MeasurementFormat f;
  try {
    if (!args.units.empty()) {
      f.units = parse_unit_declaration(args.units, "--units", 1);
      if (f.units.empty()) throw CommandError("--units: no unit given (e.g. --units 'mm deg')");
    }
    if (!args.columns.empty()) f.columns = parse_column_map(args.columns, "--columns");
    f.inverse_poses = args.inverse_poses;
  } catch (const ParseError& e) {
    const std::string& option = e.where().file;
    const std::string& value = option == "--units" ? args.units : args.columns;
    throw CommandError(option + ": " + e.message() + " at character " + std::to_string(e.where().column) + " of '" +
                           value + "'",
                       {.option = option, .value = value});
  }
  return f;
}

void bind_sigma_options(CommandBuilder& command, SigmaArguments& args) {
  command.bind({{"--position-sigma", &args.position}, {"--orientation-sigma", &args.orientation}});
}

namespace {

// One value for all three coordinates or one each, positive.
Eigen::Vector3d sigmas(const std::string& text, Motion dimension, const std::string& option) {
  const std::vector<QuantityText> values = parse_quantity_list(text, option);
  if (values.size() != 1 && values.size() != 3)
    throw CommandError(option + ": one value or three (x,y,z) expected, got '" + text + "'", {.option = option, .value = text});
  Eigen::Vector3d s;
  for (int k = 0; k < 3; ++k) {
    const QuantityText& v = values[values.size() == 1 ? 0 : static_cast<std::size_t>(k)];
    if (v.dimension && *v.dimension != dimension)
      throw CommandError(option + ": " + std::string(dimension_name(dimension)) + "s expected (units " +
                             std::string(unit_names(dimension)) + "), got '" + text + "'",
                         {.option = option, .value = text});
    s[k] = v.value * v.to_si;
    if (!(s[k] > 0)) throw CommandError(option + ": must be positive, got '" + text + "'", {.option = option, .value = text});
  }
  return s;
}

}  // namespace

void apply_sigmas(const SigmaArguments& args, Measurement observed, Observations& obs) {
  if (args.position.empty() && args.orientation.empty()) return;
  if (obs.measurement_scale.size() != 0)
    throw CommandError("--position-sigma, --orientation-sigma: the data file gives each row's sigma_p already; use one or the other");
  if (args.position.empty()) throw CommandError("--orientation-sigma: give --position-sigma too; the two are weighed against each other");
  const bool pose = observed == Measurement::Pose;
  if (!args.orientation.empty() && !pose) throw CommandError("--orientation-sigma: the data measure positions only");
  if (args.orientation.empty() && pose)
    throw CommandError("--position-sigma: pose data need --orientation-sigma too, to weigh orientation against position");
  const Eigen::Vector3d position = sigmas(args.position, Motion::Translation, "--position-sigma");
  const double reference = position.minCoeff();
  obs.coordinate_scale.resize(pose ? 6 : 3);
  obs.coordinate_scale.head<3>() = reference * position.cwiseInverse();
  if (pose) obs.coordinate_scale.tail<3>() = reference * sigmas(args.orientation, Motion::Rotation, "--orientation-sigma").cwiseInverse();
}

}  // namespace kinsynth::cli
