// The 4x4 homogeneous matrix of one elementary motion as a GiNaC matrix.
#pragma once

#include <ginac/ginac.h>

#include "model/model.hpp"

namespace kinsynth::symbolic {

// A translation by `distance` along `axis`.
GiNaC::matrix translation_matrix(Axis axis, const GiNaC::ex& distance);

// A rotation about `axis` given the cosine and sine of its angle, so that a
// caller can pass symbols bound to cos/sin and compute each only once.
GiNaC::matrix rotation_matrix(Axis axis, const GiNaC::ex& cosine, const GiNaC::ex& sine);

}  // namespace kinsynth::symbolic
