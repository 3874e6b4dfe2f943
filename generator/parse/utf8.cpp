#include "parse/utf8.hpp"

namespace kinsynth {

bool utf8_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

std::size_t utf8_length(std::string_view s) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char lead = b(0);
  if (lead < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    n = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    n = 3;
    if (lead == 0xE0) lo = 0xA0;
    if (lead == 0xED) hi = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    n = 4;
    if (lead == 0xF0) lo = 0x90;
    if (lead == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (s.size() < n || b(1) < lo || b(1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (!utf8_continuation_byte(s[i])) return 0;
  return n;
}

std::string hex_byte(char c) {
  static constexpr char digits[] = "0123456789ABCDEF";
  const auto u = static_cast<unsigned char>(c);
  return std::string("0x") + digits[u >> 4] + digits[u & 0xF];
}

std::optional<TextProblem> utf8_problem(std::string_view text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++column) {
    const std::size_t n = utf8_length(text.substr(i));
    if (n == 0)
      return TextProblem{line, column,
                         "invalid UTF-8: byte " + hex_byte(text[i]) +
                             (utf8_continuation_byte(text[i]) ? " (a continuation byte without a lead byte)" : "")};
    if (text[i] == '\0') return TextProblem{line, column, "a NUL byte in the text"};
    if (text[i] == '\n') ++line, column = 0;
    i += n;
  }
  return std::nullopt;
}

}  // namespace kinsynth
