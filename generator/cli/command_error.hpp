// A failure of a command that is the user's to fix (bad argument, missing
// file); main() prints it and exits non-zero.
#pragma once

#include <stdexcept>

namespace kinsynth::cli {

class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kinsynth::cli
