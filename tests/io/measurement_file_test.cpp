// Measurement files: exact round trip and errors with their place.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "io/measurement_file.hpp"
#include "estimation/simulation.hpp"
#include "parse/parse_error.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

const Model& planar() {
  static const Model m = parse_model("chain Rz(q1) [Tx]_1 Tz(q2) [Tx]_2\nTx1 = 0.25\nTx2 = 0.16\n");
  return m;
}

void check_error(const std::string& text, int line, int column, const std::string& fragment) {
  CAPTURE(text);
  try {
    parse_measurements(planar(), text, "data.csv");
    FAIL("no error");
  } catch (const ParseError& e) {
    CHECK(e.where().file == "data.csv");
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    CHECK(e.message().find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("measurements read back exactly what was written") {
  std::mt19937_64 rng(1);
  for (Measurement kind : {Measurement::Position, Measurement::Pose}) {
    MeasurementTable t;
    t.kind = kind;
    t.observations = simulate_observations(planar(), kind, random_configurations(planar(), 7, rng),
                                           planar().nominal_parameters(), 1e-4, rng);
    const MeasurementTable back = parse_measurements(planar(), format_measurements(planar(), t, "test"), "x.csv");
    CHECK(back.kind == kind);
    CHECK(back.observations.configurations == t.observations.configurations);
    CHECK(back.observations.measured == t.observations.measured);
  }
}

TEST_CASE("columns may come in any order and values may carry units") {
  const MeasurementTable t = parse_measurements(planar(), "# c\nx, q2, y, z, q1\n1mm, 20mm, 2, 3, 90deg\n", "d.csv");
  CHECK(t.observations.configurations(0, 0) == doctest::Approx(std::numbers::pi / 2));
  CHECK(t.observations.configurations(1, 0) == doctest::Approx(0.02));
  CHECK(t.observations.measured(0, 0) == doctest::Approx(0.001));
  CHECK(t.observations.measured(1, 0) == 2);
}

TEST_CASE("malformed measurement files name the place") {
  check_error("q1, q2, x, y, w\n", 1, 15, "unknown column 'w'");
  check_error("q1, x, y, z\n", 1, 1, "missing column for joint 'q2'");
  check_error("q1, q2, x, y, z\n0, 0, 1, 2\n", 2, 11, "5 values expected, found 4");
  check_error("q1, q2, x, y, z\n0, 0, 1, 2, 3, 4\n", 2, 16, "more values");
  check_error("q1, q2, x, y, z\n0, 0, 1, 2, 3furlong\n", 2, 14, "unknown unit");
  check_error("q1, q2, x, y, z\n0, 5deg, 1, 2, 3\n", 2, 5, "lengths");
  check_error("q1, q2, x, y, z\n0, 0, 1.2.3, 2, 3\n", 2, 7, "bad number");
  check_error("q1, q2, x, y, z, rx\n", 1, 1, "rx, ry and rz");
  check_error("q1, q2, x, y, z\n", 1, 1, "no measurements");
}

TEST_CASE("--inverse-poses: each pose read as its inverse; one that overflows is refused at its line") {
  MeasurementFormat inverse;
  inverse.inverse_poses = true;
  // Rz(pi/2) at (1, 2, 3): its inverse is Rz(-pi/2) at -Rz(-pi/2) (1, 2, 3) = (-2, 1, -3).
  const MeasurementTable t = parse_measurements(
      planar(), "q1, q2, x, y, z, rx, ry, rz\n0, 0, 1, 2, 3, 0, 0, 1.5707963267948966\n", "cam.csv", inverse);
  CHECK(std::abs(t.observations.measured(0, 0) + 2) < 1e-15);
  CHECK(std::abs(t.observations.measured(1, 0) - 1) < 1e-15);
  CHECK(t.observations.measured(2, 0) == -3);
  CHECK(t.observations.measured(5, 0) == -std::numbers::pi / 2);
  // Turned 45 deg, a position of 1.7e308 along x and y has an x of 2.4e308
  // in the end frame: no double holds it.
  try {
    parse_measurements(planar(),
                       "q1, q2, x, y, z, rx, ry, rz\n0, 0, 0, 0, 0, 0, 0, 0\n"
                       "0, 0, 1.7e308, 1.7e308, 0, 0, 0, 0.7853981633974483\n",
                       "far.csv", inverse);
    FAIL("no error");
  } catch (const ParseError& e) {
    CHECK(e.where().line == 3);
    CHECK(e.message().find("the inverse of this pose is not finite") != std::string::npos);
  }
}

TEST_CASE("a coordinate named twice in the header is refused where it repeats") {
  // Otherwise the column of the coordinate not named is never written and
  // is read uninitialised.
  check_error("q1, q2, x, x, z\n0, 0, 1, 2, 3\n", 1, 12, "column 'x' given twice");
  check_error("q1, q2, x, y, z, rx, rx, rz\n0, 0, 1, 2, 3, 0, 0, 0\n", 1, 22, "column 'rx' given twice");
  check_error("q1, q2, z, y, z\n", 1, 15, "column 'z' given twice");
}

TEST_CASE("an empty field is refused instead of shifting the columns") {
  // "0,,1,2,3,4": one field empty and one value extra, the same count of
  // numbers as the header's columns.
  check_error("q1, q2, x, y, z\n0,,1,2,3,4\n", 2, 3, "empty field before this comma");
  check_error("q1, q2, x, y, z\n0, 0, 1, 2, 3,\n", 2, 14, "empty field after this comma");
  check_error("q1, q2, x, y, z\n,0, 0, 1, 2, 3\n", 2, 1, "empty field before this comma");
  check_error("q1,, q2, x, y, z\n", 1, 4, "empty field before this comma");
}

TEST_CASE("a measurement file that is a directory or endless is refused") {
  CHECK_THROWS_WITH_AS(load_measurements(planar(), KINSYNTH_ROBOTS_DIR),
                       doctest::Contains("is a directory, not a measurement file"), ParseError);
  CHECK_THROWS_WITH_AS(load_measurements(planar(), "/dev/zero"), doctest::Contains("larger than the limit"), ParseError);
}
