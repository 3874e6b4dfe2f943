// The paper's complete redundant model (eq. 5): a six-parameter block
// [Tx Ty Tz Rx Ry Rz] at the base and after every joint, and an offset per
// joint, carrying the nominal geometry of the given model.
#pragma once

#include "model/model.hpp"

namespace kinsynth {

// Block i (0 = base, i = after joint i) holds the nominal transform between
// joint i and joint i+1 as translation (Tx Ty Tz) and rotation
// R = Rx Ry Rz. Joint factors, their axes, offsets, limits and the tool point
// are those of `nominal`; the result reproduces nominal's forward kinematics
// at every configuration.
Model complete_model(const Model& nominal);

}  // namespace kinsynth
