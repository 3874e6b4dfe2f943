// Errors in model input, with the place they were found.
#pragma once

#include <string>

#include "error/error.hpp"

namespace kinsynth {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in characters
};

// what() reads "file:line:column: error: message", the form editors jump to;
// an error about the file as a whole (line 0) reads "file: error: message".
class ParseError : public Error {
 public:
  ParseError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  // what() itself: it starts with the place.
  std::string diagnostic() const override { return what(); }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace kinsynth
