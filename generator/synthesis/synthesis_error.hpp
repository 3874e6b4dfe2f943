// A model or a request the synthesis cannot serve (e.g. the rules method on
// axes that are neither parallel nor perpendicular); main() reports it.
#pragma once

#include <stdexcept>

namespace kinsynth {

class SynthesisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kinsynth
