// Doubles as GiNaC numbers.
#pragma once

#include <ginac/ginac.h>

namespace kinsynth::symbolic {

// An integral double (0, 1, -1, 2, ...) becomes an exact integer, so that
// GiNaC's automatic simplification removes additions of 0 and
// multiplications by 0 and 1; any other value becomes a floating number.
GiNaC::ex number(double v);

}  // namespace kinsynth::symbolic
