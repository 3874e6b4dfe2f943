// Strings that reach generated C++: names that become identifiers, and text
// that becomes a comment or a string literal. Nothing from the input may
// change what the emitted code means.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace kinsynth {

// Why `name` cannot be an identifier of generated code, or nothing when it
// can: it must be ASCII letters, digits and '_' not starting with a digit,
// neither a C++ keyword nor `std` nor a standard macro (NULL, errno, ...),
// nor reserved to the implementation (`_Upper`, anything with `__`).
std::optional<std::string> cpp_identifier_problem(std::string_view name);

// `text` for a // comment: printable ASCII is kept, a backslash and every
// other byte (newline, carriage return, non-ASCII) become \\ and \xNN, so the
// comment ends where the line does and cannot splice the next line.
std::string cpp_comment_text(std::string_view text);

// `text` as a C++ string literal with its quotes: '"' and '\' escaped,
// bytes outside printable ASCII written as octal escapes (three digits, so
// no following character can extend them).
std::string cpp_string_literal(std::string_view text);

}  // namespace kinsynth
