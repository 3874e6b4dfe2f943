// Errors in model input, with the place they were found.
#pragma once

#include <stdexcept>
#include <string>

namespace kinsynth {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in characters
};

// what() reads "file:line:column: error: message", the form editors jump to;
// an error about the file as a whole (line 0) reads "file: error: message".
class ParseError : public std::runtime_error {
 public:
  ParseError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace kinsynth
