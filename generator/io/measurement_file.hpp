// Measurement files: one measurement per line, comma-separated, with a
// header naming the columns. The joint columns carry the model's joint
// variables (any order), then x, y, z of the tool point and, for full-pose
// measurements, rx, ry, rz (the rotation vector of the end frame). Values
// are metres and radians unless a unit follows the number ("30deg",
// "412.5mm"); '#' starts a comment.
//
//   # puma560, position
//   q1, q2, q3, q4, q5, q6, x, y, z
//   0, -45deg, 180deg, 0, 45deg, 0, -0.0143, -0.1500, -0.6963
#pragma once

#include <filesystem>
#include <string>

#include "estimation/least_squares.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct MeasurementTable {
  Observations observations;   // configurations in model joint order
  Measurement kind = Measurement::Position;  // Pose when rx, ry, rz are present
};

// Throws ParseError (file, line, column) for a malformed file: unknown or
// missing columns, a row with the wrong number of values, a bad number or
// unit, no rows.
MeasurementTable parse_measurements(const Model& model, std::string_view text, const std::string& file);
MeasurementTable load_measurements(const Model& model, const std::filesystem::path& path);

// Plans and candidate poses: the same format with only the joint columns
// required; measured columns, when present, are checked and left out.
Eigen::MatrixXd parse_configurations(const Model& model, std::string_view text, const std::string& file);
Eigen::MatrixXd load_configurations(const Model& model, const std::filesystem::path& path);
// The joint columns only, one configuration per line, numbers that read back exactly.
std::string format_configurations(const Model& model, const Eigen::MatrixXd& configurations, const std::string& comment);

// The file text for `table`, with numbers that read back exactly.
std::string format_measurements(const Model& model, const MeasurementTable& table, const std::string& comment);

}  // namespace kinsynth
