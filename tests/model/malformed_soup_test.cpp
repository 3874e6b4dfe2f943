// Robustness: text made of the language's own pieces, in any order, and
// valid models with a piece deleted, repeated, swapped or inserted, either
// parses or fails with a ParseError that points inside the text; never
// another exception, a crash or a hang.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <random>
#include <sstream>

#include "parse/parser.hpp"

namespace kinsynth {
namespace {

constexpr std::array<const char*, 34> pieces = {
    "chain", "robot", "limits", "tool", "dh standard", "dh modified", "end", "[", "]", "_1", "_0", "(", ")",
    "Tx", "Rz", "Ty1", "Rz(q1)", "Tz(q2)", "q1", "q2", "dq1", "=", ",", ":", "\xC2\xB0", "^o", "0.5", "-90",
    "1.2.3", "deg", "mm", "R", "P", "#"};

const std::array<const char*, 3> valid_models = {
    "robot a\nchain [Tx Ty Tz]_0 Rz(q1) [Tx Rx]_1 Tz(q2) [Ry Rz]_2\nTx1 = 0.4\ndq2 = 10 mm\nlimits q1 -90deg 90deg\n"
    "tool 0 0 0.1\n",
    "dh standard\nq1 R 0 90deg 0.3 0\nq2 P 0.1 0 0 0\nend\nchain Rx(90deg) [Tx]_3\n",
    "chain [Tx Ty^o]_0 Rz(q1)\xC2\xB0 Ty2 Rx(q3)\nTy2 = 5cm\n"};

// Words and lines of a text: mutations act on the blank-separated words.
std::vector<std::vector<std::string>> split(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    lines.emplace_back();
    for (std::string w; words >> w;) lines.back().push_back(w);
  }
  return lines;
}

std::string mutated(const std::string& valid, std::mt19937& rng) {
  auto lines = split(valid);
  auto& line = lines[std::uniform_int_distribution<std::size_t>(0, lines.size() - 1)(rng)];
  const std::size_t at = std::uniform_int_distribution<std::size_t>(0, line.empty() ? 0 : line.size() - 1)(rng);
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0: if (!line.empty()) line.erase(line.begin() + static_cast<long>(at)); break;
    case 1: if (!line.empty()) line.insert(line.begin() + static_cast<long>(at), line[at]); break;
    case 2: if (at + 1 < line.size()) std::swap(line[at], line[at + 1]); break;
    default:
      line.insert(line.begin() + static_cast<long>(std::min(at, line.size())),
                  pieces[std::uniform_int_distribution<std::size_t>(0, pieces.size() - 1)(rng)]);
  }
  std::string out;
  for (const auto& l : lines) {
    for (std::size_t i = 0; i < l.size(); ++i) out += (i ? " " : "") + l[i];
    out += "\n";
  }
  return out;
}

std::string soup(std::mt19937& rng) {
  std::string out;
  const int lines = std::uniform_int_distribution<int>(1, 6)(rng);
  for (int l = 0; l < lines; ++l) {
    const int n = std::uniform_int_distribution<int>(0, 8)(rng);
    for (int i = 0; i < n; ++i)
      out += std::string(i ? " " : "") + pieces[std::uniform_int_distribution<std::size_t>(0, pieces.size() - 1)(rng)];
    out += "\n";
  }
  return out;
}

TEST_CASE("mutated models and random piece sequences parse or fail with a located ParseError") {
  std::mt19937 rng(101);
  int parsed = 0, rejected = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::string text = trial % 2 == 0 ? mutated(valid_models[static_cast<std::size_t>(trial / 2) % 3], rng) : soup(rng);
    const int line_count = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    INFO(text);
    try {
      parse_model(text, "soup.kin");
      ++parsed;
    } catch (const ParseError& e) {
      ++rejected;
      CHECK(e.where().line >= 1);
      CHECK(e.where().line <= line_count);
      CHECK(e.where().column >= 1);
      // at most one past the last character of the line it names
      std::istringstream in(text);
      std::string line;
      for (int l = 0; l < e.where().line; ++l) std::getline(in, line);
      const auto characters = std::count_if(line.begin(), line.end(), [](char c) { return (c & 0xC0) != 0x80; });
      CHECK(e.where().column <= characters + 1);
    } catch (const std::exception& e) {
      FAIL("escaped as another exception: " << e.what());
    }
  }
  // Both outcomes must occur for the test to mean anything.
  CHECK(parsed > 100);
  CHECK(rejected > 100);
}

}  // namespace
}  // namespace kinsynth
