#include "symbolic/number.hpp"

#include <cmath>

namespace kinsynth::symbolic {

GiNaC::ex number(double v) {
  if (v == std::trunc(v) && std::abs(v) < 1e15) return GiNaC::numeric(static_cast<long>(v));
  return GiNaC::numeric(v);
}

}  // namespace kinsynth::symbolic
