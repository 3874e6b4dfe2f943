// A failure of the code generator: a bad template, a model it cannot
// express, an invalid name.
#pragma once

#include "error/error.hpp"

namespace kinsynth {

class CodegenError : public Error {
 public:
  using Error::Error;
};

}  // namespace kinsynth
