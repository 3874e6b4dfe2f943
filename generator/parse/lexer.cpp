#include "parse/lexer.hpp"

#include "parse/utf8.hpp"

#include <cctype>
#include <charconv>

namespace kinsynth {
namespace {

bool word_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

class LineScanner {
 public:
  LineScanner(std::string_view line, const std::string& file, int line_number)
      : line_(line), file_(file), line_number_(line_number) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    if (line_number_ == 1 && line_.starts_with("\xEF\xBB\xBF"))
      fail(1, "the file starts with a UTF-8 byte-order mark (bytes EF BB BF); save it without one");
    validate_utf8();
    while (true) {
      while (pos_ < line_.size() && (line_[pos_] == ' ' || line_[pos_] == '\t' || line_[pos_] == '\r'))
        advance();
      if (pos_ >= line_.size() || line_[pos_] == '#') break;
      out.push_back(next());
    }
    Token end;
    end.kind = Token::Kind::End;
    end.column = column_;
    out.push_back(end);
    return out;
  }

 private:
  // One character on; the line is valid UTF-8 (validate_utf8), so the
  // continuation bytes after a lead byte belong to its character.
  void advance() {
    ++pos_;
    while (pos_ < line_.size() && utf8_continuation_byte(line_[pos_])) ++pos_;
    ++column_;
  }

  // Rejects bytes that are not UTF-8 before any token is formed, so that no
  // stray byte can end up inside a word (and from there in generated code).
  void validate_utf8() const {
    int column = 1;
    for (std::size_t i = 0; i < line_.size(); ++column) {
      const std::size_t n = utf8_length(line_.substr(i));
      if (n == 0)
        fail(column, "invalid UTF-8: byte " + hex_byte(line_[i]) +
                         (utf8_continuation_byte(line_[i]) ? " (a continuation byte without a lead byte)" : ""));
      if (n == 1 && (static_cast<unsigned char>(line_[i]) < 0x20 || line_[i] == 0x7F) && line_[i] != '\t' &&
          line_[i] != '\r')
        fail(column, "control character " + hex_byte(line_[i]) + " in the text");
      i += n;
    }
  }

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw ParseError({file_, line_number_, column}, message);
  }

  Token next() {
    Token t;
    t.column = column_;
    const std::size_t start = pos_;
    const char c = line_[pos_];
    if (line_.substr(pos_).starts_with("\xC2\xB0") || line_.substr(pos_).starts_with("^o")) {
      t.kind = Token::Kind::FixedMark;
      if (c == '^') advance();
      advance();
      t.text = std::string(line_.substr(start, pos_ - start));
      return t;
    }
    if (word_start(c)) {
      while (pos_ < line_.size() && word_char(line_[pos_])) advance();
      t.kind = Token::Kind::Word;
      t.text = std::string(line_.substr(start, pos_ - start));
      return t;
    }
    const bool signed_number = (c == '-' || c == '+') && pos_ + 1 < line_.size() &&
                               (digit(line_[pos_ + 1]) || line_[pos_ + 1] == '.');
    if (digit(c) || c == '.' || signed_number) return number();
    if (std::string_view("[]()=,:").find(c) != std::string_view::npos) {
      advance();
      t.kind = Token::Kind::Punct;
      t.text = std::string(1, c);
      return t;
    }
    const std::size_t length = utf8_length(line_.substr(pos_));
    fail(column_, "unexpected character '" + std::string(line_.substr(pos_, length)) + "'");
  }

  // A number runs over digits, '.', and an exponent; anything number-like
  // that from_chars cannot read whole ("1.2.3", "1e") is a bad number.
  Token number() {
    Token t;
    t.kind = Token::Kind::Number;
    t.column = column_;
    const std::size_t start = pos_;
    if (line_[pos_] == '+' || line_[pos_] == '-') advance();
    while (pos_ < line_.size()) {
      const char c = line_[pos_];
      if (digit(c) || c == '.') {
        advance();
      } else if ((c == 'e' || c == 'E') && pos_ + 1 < line_.size() &&
                 (digit(line_[pos_ + 1]) || line_[pos_ + 1] == '-' || line_[pos_ + 1] == '+')) {
        advance();
        if (line_[pos_] == '-' || line_[pos_] == '+') advance();
      } else {
        break;
      }
    }
    t.text = std::string(line_.substr(start, pos_ - start));
    std::string_view digits = t.text;
    if (digits.starts_with('+')) digits.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), t.number);
    if (ec == std::errc::result_out_of_range && ptr == digits.data() + digits.size())
      fail(t.column, "number '" + t.text + "' is out of the range of a double");
    if (ec != std::errc() || ptr != digits.data() + digits.size())
      fail(t.column, "bad number '" + t.text + "'");
    return t;
  }

  std::string_view line_;
  const std::string& file_;
  int line_number_;
  std::size_t pos_ = 0;
  int column_ = 1;
};

bool is_comma(const Token& t) { return t.kind == Token::Kind::Punct && t.text == ","; }

}  // namespace

void reject_empty_fields(const std::vector<Token>& tokens, const std::string& file, int line_number) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (!is_comma(tokens[i])) continue;
    const bool nothing_before = i == 0 || is_comma(tokens[i - 1]);
    const bool nothing_after = i + 1 == tokens.size() || tokens[i + 1].kind == Token::Kind::End;
    if (nothing_before || nothing_after)
      throw ParseError({file, line_number, tokens[i].column},
                       nothing_before ? "empty field before this comma" : "empty field after this comma");
  }
}

std::vector<Token> tokenize_line(std::string_view line, const std::string& file, int line_number) {
  return LineScanner(line, file, line_number).run();
}

}  // namespace kinsynth
