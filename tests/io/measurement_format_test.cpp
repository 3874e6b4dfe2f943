// Measurement files from other software: declared units, mapped and
// ignored columns, quaternions, weights; and their errors with the place.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "estimation/simulation.hpp"
#include "io/measurement_file.hpp"
#include "parse/parse_error.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

const Model& planar() {
  static const Model m = parse_model("chain Rz(q1) [Tx]_1 Tz(q2) [Tx]_2\nTx1 = 0.25\nTx2 = 0.16\n");
  return m;
}

MeasurementFormat with_units(const std::string& text) {
  MeasurementFormat f;
  f.units = parse_unit_declaration(text, "--units", 1);
  return f;
}

void check_error(const std::string& text, int line, int column, const std::string& fragment,
                 const MeasurementFormat& format = {}) {
  CAPTURE(text);
  try {
    parse_measurements(planar(), text, "data.csv", format);
    FAIL("no error");
  } catch (const ParseError& e) {
    CHECK(e.where().file == "data.csv");
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    CHECK_MESSAGE(e.message().find(fragment) != std::string::npos, e.message());
  }
}

}  // namespace

TEST_CASE("a file's unit declaration applies to the values written without a unit") {
  // q1 is an angle, q2 (prismatic) a length; 90 deg = pi/2, 20 mm = 0.02 m.
  const MeasurementTable t =
      parse_measurements(planar(), "# units: mm deg\nq1, q2, x, y, z\n90, 20, 1, 2m, 3cm\n", "d.csv");
  CHECK(t.observations.configurations(0, 0) == doctest::Approx(std::numbers::pi / 2).epsilon(1e-15));
  CHECK(t.observations.configurations(1, 0) == doctest::Approx(0.02).epsilon(1e-15));
  CHECK(t.observations.measured(0, 0) == doctest::Approx(0.001).epsilon(1e-15));
  CHECK(t.observations.measured(1, 0) == 2.0);   // its own unit wins
  CHECK(t.observations.measured(2, 0) == doctest::Approx(0.03).epsilon(1e-15));
}

TEST_CASE("--units has the same effect as the file's declaration, and the two must agree") {
  const std::string body = "q1, q2, x, y, z\n90, 20, 1, 2, 3\n";
  const MeasurementTable by_file = parse_measurements(planar(), "# units: mm, deg\n" + body, "d.csv");
  const MeasurementTable by_option = parse_measurements(planar(), body, "d.csv", with_units("mm deg"));
  CHECK(by_file.observations.configurations == by_option.observations.configurations);
  CHECK(by_file.observations.measured == by_option.observations.measured);
  // Both say the same: accepted. Each gives one dimension: they combine.
  CHECK_NOTHROW(parse_measurements(planar(), "# units: mm deg\n" + body, "d.csv", with_units("deg mm")));
  const MeasurementTable combined = parse_measurements(planar(), "# units: deg\n" + body, "d.csv", with_units("mm"));
  CHECK(combined.observations.measured(0, 0) == doctest::Approx(0.001));
  check_error("# units: m deg\n" + body, 1, 10, "the file declares m but --units says mm", with_units("mm"));
}

TEST_CASE("malformed unit declarations name their place") {
  const std::string body = "q1, q2, x, y, z\n0, 0, 1, 2, 3\n";
  check_error("# units: mm furlong\n" + body, 1, 13, "'furlong' is not a unit");
  check_error("# units: mm cm\n" + body, 1, 13, "two length units");
  check_error("# units:\n" + body, 1, 9, "names no unit");
  check_error("# units: mm\n# units: mm\n" + body, 2, 9, "declared twice");
  check_error(body + "# units: mm\n", 3, 9, "before the header");
  CHECK_THROWS_WITH_AS(parse_unit_declaration("mm, mile", "--units", 1), doctest::Contains("'mile' is not a unit"),
                       ParseError);
}

TEST_CASE("--columns maps the file's names, and ignored columns may hold anything") {
  MeasurementFormat f;
  f.columns = parse_column_map("X=x, Y=y,Z=z, joint1=q1, joint2=q2, id=ignore, time=ignore", "--columns");
  const MeasurementTable t = parse_measurements(
      planar(), "id, time, joint1, joint2, X, Y, Z\nP-12, 2026-12-17T01:02:03.5, 0.5, 0.1, 1, 2, 3\n", "d.csv", f);
  CHECK(t.observations.configurations(0, 0) == 0.5);
  CHECK(t.observations.configurations(1, 0) == 0.1);
  CHECK(t.observations.measured(0, 0) == 1.0);
  CHECK(t.observations.measured(2, 0) == 3.0);
  // Blank-separated rows skip one word or number per ignored column.
  MeasurementFormat g;
  g.columns = parse_column_map("id=ignore", "--columns");
  const MeasurementTable b = parse_measurements(planar(), "id q1 q2 x y z\nP7 0.5 0.1 1 2 3\n", "d.csv", g);
  CHECK(b.observations.measured(1, 0) == 2.0);
  check_error("id, q1, q2, x, y, z\n", 1, 1, "unknown column 'id'");
  check_error("X, q1, q2, x, y, z\n", 1, 12, "column 'x' given twice", [] {
    MeasurementFormat m;
    m.columns = parse_column_map("X=x", "--columns");
    return m;
  }());
  MeasurementFormat typo;
  typo.columns = parse_column_map("Xx=x", "--columns");
  check_error("q1, q2, x, y, z\n", 1, 1, "--columns maps 'Xx', which the header does not have", typo);
  MeasurementFormat ids;
  ids.columns = parse_column_map("id=ignore", "--columns");
  check_error("id, q1, q2, x, y, z\nP1, 0, 0, 1mm, 2, 3, 4\n", 2, 21, "6 values expected, found 7", ids);
  check_error("id, q1, q2, x, y, z\nP1, 0, 0, 1 2, 2, 3\n", 2, 13, "one value per field", ids);
  CHECK_THROWS_WITH_AS(parse_column_map("X=x, Y", "--columns"), doctest::Contains("'Y' is not NAME=ROLE"), ParseError);
  CHECK_THROWS_WITH_AS(parse_column_map("X=x, X=y", "--columns"), doctest::Contains("mapped twice"), ParseError);
}

TEST_CASE("a pose's orientation may be a quaternion: unit to 1 %, normalised, either sign") {
  // 90 deg about z: q = (cos 45, 0, 0, sin 45), rotation vector (0, 0, pi/2).
  const double c = std::sqrt(0.5);
  const std::string header = "q1, q2, x, y, z, qw, qx, qy, qz\n";
  for (const double sign : {1.0, -1.0})
    for (const double length : {1.0, 0.992, 1.009}) {
      const double w = sign * length * c, z = sign * length * c;
      const MeasurementTable t = parse_measurements(
          planar(), header + "0, 0, 1, 2, 3, " + std::to_string(w) + ", 0, 0, " + std::to_string(z) + "\n", "d.csv");
      CHECK(t.kind == Measurement::Pose);
      CHECK(t.quaternions);
      CHECK(t.observations.measured(3, 0) == doctest::Approx(0.0));
      CHECK(t.observations.measured(5, 0) == doctest::Approx(std::numbers::pi / 2).epsilon(1e-6));
    }
  check_error(header + "0, 0, 1, 2, 3, 0, 0, 0, 0\n", 2, 16, "the quaternion qw, qx, qy, qz is zero");
  // Three times a unit quaternion, and a position read as qw: not rotations.
  check_error(header + "0, 0, 1, 2, 3, 3, 0, 0, 0\n", 2, 16, "has norm 3, not 1");
  check_error(header + "0, 0, 1, 2, 3, 0.9, 0.2, 0.1, 0\n", 2, 16, "has norm 0.92736");
  check_error(header + "0, 0, 1, 2, 3, 1deg, 0, 0, 0\n", 2, 17, "a quaternion component has no unit");
  check_error("q1, q2, x, y, z, qw, qx, qy\n", 1, 1, "all of qw, qx, qy and qz");
  check_error("q1, q2, x, y, z, rx, ry, rz, qw, qx, qy, qz\n", 1, 1, "give the orientation once");
}

TEST_CASE("a weight column gives each measurement its weight") {
  const MeasurementTable t = parse_measurements(planar(), "q1, q2, x, y, z, weight\n0, 0, 1, 2, 3, 0.25\n0, 0, 1, 2, 3, 4\n", "d");
  REQUIRE(t.observations.weights.size() == 2);
  CHECK(t.observations.weights[0] == 0.25);
  CHECK(t.observations.weights[1] == 4.0);
  check_error("q1, q2, x, y, z, weight\n0, 0, 1, 2, 3, 0\n", 2, 16, "a weight must be positive");
  check_error("q1, q2, x, y, z, weight\n0, 0, 1, 2, 3, -1\n", 2, 16, "a weight must be positive");
  check_error("q1, q2, x, y, z, weight\n0, 0, 1, 2, 3, 1mm\n", 2, 17, "a weight has no unit");
}

TEST_CASE("written in declared units, with quaternions, ids and weights, a table reads back") {
  std::mt19937_64 rng(3);
  MeasurementTable t;
  t.kind = Measurement::Pose;
  t.observations = simulate_observations(planar(), Measurement::Pose, random_configurations(planar(), 9, rng),
                                         planar().nominal_parameters(), 1e-4, rng);
  t.observations.weights = Eigen::VectorXd::LinSpaced(9, 0.5, 2.0);
  MeasurementLayout layout;
  layout.units = parse_unit_declaration("mm deg", "test", 1);
  layout.quaternions = true;
  layout.point_ids = true;
  const std::string text = format_measurements(planar(), t, "test", layout);
  CHECK(text.find("# units: mm deg\npoint, q1, q2, x, y, z, qw, qx, qy, qz, weight\n") != std::string::npos);
  MeasurementFormat f;
  f.columns = parse_column_map("point=ignore", "--columns");
  const MeasurementTable back = parse_measurements(planar(), text, "x.csv", f);
  CHECK(back.kind == Measurement::Pose);
  // Within a few roundings of the unit factors (mm, deg) and of the
  // quaternion's conversion.
  CHECK((back.observations.configurations - t.observations.configurations).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((back.observations.measured - t.observations.measured).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(back.observations.weights == t.observations.weights);
}
