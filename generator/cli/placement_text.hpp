// The measuring frame's placement on the command line and in files:
// "x, y, z, rx, ry, rz" of the block [Tx Ty Tz Rx Ry Rz] (translation
// first, R = Rx Ry Rz), lengths then angles.
#pragma once

#include <string>

#include "kinematics/block_decomposition.hpp"

namespace kinsynth::cli {

// Six values, lengths then angles. Either every value carries its unit
// ("100mm, 2m, 0.5m, 0deg, 0deg, 145deg") or none does (metres and
// radians); a mix is refused, so that "20, 10, 50mm, ..." can never be read
// as 20 m. Throws CommandError naming `option`.
BlockValues parse_placement(const std::string& text, const std::string& option);
// "x mm, y mm, z mm, rx deg, ry deg, rz deg" that parse_placement reads back.
std::string format_placement(const BlockValues& v);

}  // namespace kinsynth::cli
