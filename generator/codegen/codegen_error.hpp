// A failure of the code generator: a bad template, a model it cannot
// express, an invalid name.
#pragma once

#include <stdexcept>

namespace kinsynth {

class CodegenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kinsynth
