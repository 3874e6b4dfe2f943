// Single-value options with units, shared by several commands.
#pragma once

#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "kinematics/jacobian.hpp"
#include "model/model.hpp"

namespace kinsynth::cli {

// The most configurations a command samples, simulates or reads options for:
// the aggregated Jacobian of that many pose measurements of a 50-column
// model takes some 240 MB, well within a workstation.
inline constexpr int max_configurations = 100000;

// One non-negative value of the given dimension ("0.2mm", "0.05deg"; SI
// without a unit). Throws CommandError naming `option`.
double parse_single_quantity(const std::string& text, Motion dimension, const std::string& option);

// An interval "lo,hi" of the given dimension, lo < hi, each value with an
// optional unit ("-90deg,90deg"; SI without a unit). Throws CommandError
// naming `option`.
std::pair<double, double> parse_interval(const std::string& text, Motion dimension, const std::string& option);

// Accepts an integer from 0 to 2^64 - 1 written in digits only, with a
// message that says so (CLI11's own prints its 309-digit upper bound).
CLI::Validator non_negative_integer();

// Accepts an integer from `lowest` to `highest` written in digits only, and
// states both bounds in its message (CLI's own number checks print the
// largest double, 309 digits, as their upper bound).
CLI::Validator integer_in(long long lowest, long long highest);

// "position" or "pose". Throws CommandError naming `option`.
Measurement parse_pose_or_position(const std::string& text, const std::string& option);

}  // namespace kinsynth::cli
