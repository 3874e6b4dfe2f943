// A model or a request the synthesis cannot serve (e.g. the rules method on
// axes that are neither parallel nor perpendicular, an unknown column
// strategy); main() reports it.
#pragma once

#include "error/error.hpp"

namespace kinsynth {

class SynthesisError : public Error {
 public:
  using Error::Error;
};

}  // namespace kinsynth
