// The one base of the errors kinsynth reports to its user: a message and the
// place it is about, where known (a file, line and column of an input, or a
// command-line option and its value). main() catches this type only, prints
// diagnostic() and exits with exit_status().
//
// User errors (bad input, a request the model cannot serve) derive from it
// in the layer that detects them: ParseError (parse/), ModelError (model/),
// InputError (here, for the algorithm stages), SynthesisError, CodegenError,
// cli::CommandError. A broken internal invariant is an InternalError
// (internal_error.hpp), never one of these.
#pragma once

#include <stdexcept>
#include <string>

namespace kinsynth {

// Where an error was found. Empty fields are unknown; every field has an
// initializer, so that a designated initializer may name only the known ones.
struct ErrorPlace {
  std::string file{};    // an input file
  int line = 0;          // 1-based; 0: the file as a whole
  int column = 0;        // 1-based, in characters
  std::string option{};  // a command-line option ("--q")
  std::string value{};   // the offending value
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, ErrorPlace place = {});

  const ErrorPlace& place() const noexcept { return place_; }

  // The line for the user: "kinsynth: error: " and what(); an error whose
  // what() already starts with its place in the form editors jump to
  // ("file:line:column: error: ...") overrides this to print what() alone.
  virtual std::string diagnostic() const;
  // 1: the input or the request is wrong, the user can fix it.
  virtual int exit_status() const noexcept { return 1; }

 private:
  ErrorPlace place_;
};

// Data or a request that an algorithm stage cannot serve (too few samples,
// a singular design, measurements that do not move a joint): the user's to
// fix, detected below the command line.
class InputError : public Error {
 public:
  using Error::Error;
};

}  // namespace kinsynth
