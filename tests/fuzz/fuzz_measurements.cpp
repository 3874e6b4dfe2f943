// libFuzzer target: the measurement-file reader on any bytes, for a fixed
// arm with a revolute, a prismatic and a revolute joint. It accepts a table
// whose every value is finite and read from the text, or throws a ParseError
// with a place; any table it accepts writes and reads back exactly.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "io/measurement_file.hpp"
#include "parse/parse_error.hpp"
#include "parse/parser.hpp"

namespace {

const kinsynth::Model& arm() {
  static const kinsynth::Model m =
      kinsynth::parse_model("robot fuzz\nchain Rz(q1) [Tx]_1 Tz(s2) [Tx Rx]_2 Rz(q3)\nTx1 = 0.3\nTx2 = 0.2\n", "arm.kin");
  return m;
}

bool all_finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kinsynth::MeasurementTable table;
  try {
    table = kinsynth::parse_measurements(arm(), text, "fuzz.csv");
  } catch (const kinsynth::ParseError& e) {
    if (e.where().line < 1 || e.where().column < 1) std::abort();
    return 0;
  }
  const kinsynth::Observations& o = table.observations;
  if (o.configurations.rows() != 3 || o.configurations.cols() != o.measured.cols() || o.measured.cols() < 1 ||
      !all_finite(o.configurations) || !all_finite(o.measured))
    std::abort();
  const std::string written = kinsynth::format_measurements(arm(), table, "fuzz");
  const kinsynth::MeasurementTable back = kinsynth::parse_measurements(arm(), written, "written.csv");
  if (back.kind != table.kind || back.observations.configurations != o.configurations ||
      back.observations.measured != o.measured) {
    std::fprintf(stderr, "measurements changed on the way through a file:\n%s\n", written.c_str());
    std::abort();
  }
  return 0;
}
