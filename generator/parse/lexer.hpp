// Splits one line of a model file into tokens, each with its column.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "parse/parse_error.hpp"

namespace kinsynth {

struct Token {
  enum class Kind { Word, Number, Punct, FixedMark, End };
  Kind kind = Kind::End;
  std::string text;   // the token as written
  double number = 0;  // Number only
  int column = 0;     // 1-based, in characters
};

// Tokens of `line` (without its newline), ending with an End token. A '#'
// starts a comment to the end of the line. The fixed mark is written '°' or
// '^o'. Throws ParseError on a character that starts no token or a malformed
// number.
std::vector<Token> tokenize_line(std::string_view line, const std::string& file, int line_number);

}  // namespace kinsynth
