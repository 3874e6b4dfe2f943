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
// '^o'. Throws ParseError on a character that starts no token, a malformed
// number, bytes that are not UTF-8, a control character other than tab and
// carriage return, and a byte-order mark at the start of line 1.
std::vector<Token> tokenize_line(std::string_view line, const std::string& file, int line_number);

// For a line that lists values (a measurement row, a list option such as
// --q "0, 30deg"): fields are separated by a comma or by blanks, so a comma
// with nothing before it, after it or between it and the next comma is an
// empty field. Throws ParseError at that comma; an empty field would
// otherwise shift every later value into the wrong column.
void reject_empty_fields(const std::vector<Token>& tokens, const std::string& file, int line_number);

}  // namespace kinsynth
