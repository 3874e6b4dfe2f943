#include "codegen/cpp_text.hpp"

#include <algorithm>
#include <array>

namespace kinsynth {
namespace {

// C++20 keywords and alternative tokens ([lex.key], [lex.digraph]).
constexpr std::array<std::string_view, 92> keywords = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
    "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
    "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default",
    "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float",
    "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not",
    "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
    "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static", "static_assert",
    "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef",
    "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while",
    "xor", "xor_eq"};

// Names the generated header's own references would resolve wrongly, and
// object-like macros of the standard library that would be expanded.
constexpr std::array<std::string_view, 10> taken = {"std",    "kinsynth", "generated", "NULL",   "EOF",
                                                    "errno",  "stdin",    "stdout",    "stderr", "assert"};

bool ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool ascii_digit(char c) { return c >= '0' && c <= '9'; }
bool printable(char c) { return c >= 0x20 && c < 0x7F; }

constexpr char hex_digits[] = "0123456789ABCDEF";

}  // namespace

std::optional<std::string> cpp_identifier_problem(std::string_view name) {
  if (name.empty()) return "it is empty";
  if (ascii_digit(name[0])) return "it starts with a digit";
  for (char c : name)
    if (!ascii_letter(c) && !ascii_digit(c) && c != '_')
      return "it holds a character other than ASCII letters, digits and '_'";
  if (std::find(keywords.begin(), keywords.end(), name) != keywords.end()) return "it is a C++ keyword";
  if (std::find(taken.begin(), taken.end(), name) != taken.end())
    return "it is taken by the standard library or the generated code";
  if (name.size() > 1 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z')
    return "a name starting with '_' and a capital letter is reserved to the implementation";
  if (name.find("__") != std::string_view::npos) return "a name holding '__' is reserved to the implementation";
  return std::nullopt;
}

std::string cpp_comment_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '\\') {
      out += "\\\\";
    } else if (printable(c)) {
      out += c;
    } else {
      const auto u = static_cast<unsigned char>(c);
      out += "\\x";
      out += hex_digits[u >> 4];
      out += hex_digits[u & 0xF];
    }
  }
  return out;
}

std::string cpp_string_literal(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (printable(c) && c != '?') {  // '?' escaped: no trigraph-like "??" sequences
      out += c;
    } else {
      const auto u = static_cast<unsigned char>(c);
      out += '\\';
      out += static_cast<char>('0' + (u >> 6));
      out += static_cast<char>('0' + ((u >> 3) & 7));
      out += static_cast<char>('0' + (u & 7));
    }
  }
  return out + "\"";
}

}  // namespace kinsynth
