// A failure of a command that is the user's to fix (bad argument, missing
// file); main() prints it and exits non-zero. The place names the option
// and its value where one is at fault.
#pragma once

#include "error/error.hpp"

namespace kinsynth::cli {

class CommandError : public Error {
 public:
  using Error::Error;
};

}  // namespace kinsynth::cli
