// UTF-8 well-formedness, for every reader of text: the lexer of model files
// and the URDF reader, whose XML parser (TinyXML) steps over a multi-byte
// character by its lead byte alone and so reads past the end of a text
// that stops inside one.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace kinsynth {

// The length of the well-formed UTF-8 sequence starting at `s` (1 for
// ASCII), or 0 when the bytes there are no UTF-8: a lone continuation byte,
// a lead byte without its continuations, an overlong or surrogate form.
std::size_t utf8_length(std::string_view s);

bool utf8_continuation_byte(char c);

// "0xD2"
std::string hex_byte(char c);

// Where a text first stops being well-formed UTF-8 or holds a NUL byte,
// as a 1-based line and column (columns count characters), and why.
struct TextProblem {
  int line = 0;
  int column = 0;
  std::string message;
};
std::optional<TextProblem> utf8_problem(std::string_view text);

}  // namespace kinsynth
