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

#include "estimation/pose_inversion.hpp"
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
  // Poses read as a camera on the flange reports them: finite or refused
  // with a place, and inverted again they are the poses as written, to
  // rounding of their size.
  if (table.kind == kinsynth::Measurement::Pose) {
    kinsynth::MeasurementFormat inverse;
    inverse.inverse_poses = true;
    kinsynth::MeasurementTable inverted;
    try {
      inverted = kinsynth::parse_measurements(arm(), text, "fuzz.csv", inverse);
    } catch (const kinsynth::ParseError& e) {
      if (e.where().line < 1 || e.where().column < 1) std::abort();
      return 0;
    }
    if (!all_finite(inverted.observations.measured)) std::abort();
    kinsynth::invert_poses(inverted.observations);
    const Eigen::MatrixXd difference = inverted.observations.measured - o.measured;
    for (Eigen::Index i = 0; i < o.measured.cols(); ++i) {
      const double size = o.measured.col(i).head<3>().cwiseAbs().maxCoeff();
      // Near the largest double the second rotation's partial sums may
      // overflow where the first did not.
      if (size > 1e300) continue;
      // Two rotations of the position by R^T and R: a few ulps of its size
      // (in all 1e-15 relative), and the rotation vector negated twice.
      if (!(difference.col(i).head<3>().cwiseAbs().maxCoeff() <= 1e-14 * size) ||
          difference.col(i).tail<3>() != Eigen::Vector3d::Zero()) {
        std::fprintf(stderr, "a pose inverted twice is not the pose:\n%.*s\n", static_cast<int>(text.size()), text.data());
        std::abort();
      }
    }
  }
  return 0;
}
