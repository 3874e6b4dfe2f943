// Measurement files: one measurement per line, comma-separated, with a
// header naming the columns. The joint columns carry the model's joint
// variables (any order), then x, y, z of the tool point and, for full-pose
// measurements, the end frame's orientation: rx, ry, rz (its rotation
// vector) or qw, qx, qy, qz (a unit quaternion, normalised on reading; q
// and -q are the same rotation). An optional column `weight` gives each
// measurement's relative weight in the fit; optional columns `sigma_p` and
// `sigma_r` (with it, for poses) give each row's standard deviation per
// position and per orientation coordinate, weighing each coordinate by
// 1/sigma^2 (Observations::measurement_scale). Values are metres and radians
// unless a unit follows the number ("30deg", "412.5mm") or the file
// declares other units before its header ("# units: mm deg"); any other
// '#' starts a comment.
//
//   # puma560, position
//   # units: mm deg
//   q1, q2, q3, q4, q5, q6, x, y, z
//   0, -45, 180, 0, 45, 0, -14.3, -150.0, -696.3
//
// Files written by other software keep their own column names: a
// MeasurementFormat maps them (`--columns X=x,Y=y,Z=z,point=ignore`), and
// columns mapped to `ignore` (a point id, a timestamp) are not read.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "estimation/least_squares.hpp"
#include "model/model.hpp"
#include "parse/units.hpp"

namespace kinsynth {

struct MeasurementTable {
  Observations observations;   // configurations in model joint order; weights when the file has a weight column
  Measurement kind = Measurement::Position;  // Pose when the file has an orientation
  bool quaternions = false;    // the orientation was given as qw, qx, qy, qz
};

// The units of values written without one: "mm deg", "mm", "deg, mm".
struct UnitDeclaration {
  struct Entry {
    std::string name;  // as written, e.g. "mm"
    Unit unit;
    int column = 0;    // where it was written
  };
  std::optional<Entry> length, angle;
  bool empty() const { return !length && !angle; }
};

// Throws ParseError naming `file`, `line` and the column (counted from
// `first_column`) of a word that is not a unit or a dimension given twice.
UnitDeclaration parse_unit_declaration(std::string_view text, const std::string& file, int line, int first_column = 1);

struct MeasurementFormat {
  // Declared by the command line (--units); a file's own "# units:" line
  // must agree with it.
  UnitDeclaration units;
  std::string units_source = "--units";
  // The file's column name -> what it holds: a joint variable, x y z, rx ry
  // rz, qw qx qy qz, weight, sigma_p, sigma_r, or ignore.
  std::vector<std::pair<std::string, std::string>> columns;
  // Every pose is the inverse of the rig's convention, the measuring frame
  // in the end frame (a camera on the flange reporting the fixed target it
  // sees): read inverted (invert_poses). Position files and per-row sigma
  // columns are refused.
  bool inverse_poses = false;
};

// "X=x, Y=y, point=ignore" as a column map. Throws ParseError naming
// `what` and the column of a malformed entry or a name mapped twice.
std::vector<std::pair<std::string, std::string>> parse_column_map(std::string_view text, const std::string& what);

// Throws ParseError (file, line, column) for a malformed file: unknown or
// missing columns, a row with the wrong number of values, a bad number or
// unit, a zero quaternion, a weight or sigma that is not positive, sigma_r
// without sigma_p or with position data, sigma_p without sigma_r for pose
// data, units that
// disagree with `format.units`, no rows.
MeasurementTable parse_measurements(const Model& model, std::string_view text, const std::string& file,
                                    const MeasurementFormat& format = {});
MeasurementTable load_measurements(const Model& model, const std::filesystem::path& path,
                                   const MeasurementFormat& format = {});

// Plans and candidate poses: the same format with only the joint columns
// required; measured columns, when present, are checked and left out.
Eigen::MatrixXd parse_configurations(const Model& model, std::string_view text, const std::string& file);
Eigen::MatrixXd load_configurations(const Model& model, const std::filesystem::path& path);
// The joint columns only, one configuration per line, numbers that read back exactly.
std::string format_configurations(const Model& model, const Eigen::MatrixXd& configurations, const std::string& comment);

// How format_measurements writes a table.
struct MeasurementLayout {
  UnitDeclaration units;     // declared in a "# units:" line, values written in them (SI when empty)
  bool quaternions = false;  // a pose's orientation as qw, qx, qy, qz (qw >= 0) instead of rx, ry, rz
  bool point_ids = false;    // a first column `point` numbering the rows from 1 (read with --columns point=ignore)
};

// The file text for `table` (with its weight column when it has weights).
// In SI units, numbers read back exactly; in declared units, to within a
// rounding of the unit factor.
std::string format_measurements(const Model& model, const MeasurementTable& table, const std::string& comment,
                                const MeasurementLayout& layout = {});

}  // namespace kinsynth
