// print_model writes a model file that parses back to the same model, for
// every reference robot and for random models of every shape the language
// allows.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "parse/lexer.hpp"
#include "parse/parser.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"
#include "support/random_model.hpp"

namespace kinsynth {
namespace {

std::vector<std::filesystem::path> reference_robot_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(KINSYNTH_ROBOTS_DIR))
    if (entry.path().extension() == ".kin") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void check_round_trip(const Model& model) {
  const std::string text = print_model(model);
  INFO("printed model:\n" << text);
  const Model reparsed = parse_model(text, "<printed>");
  CHECK(reparsed == model);
  // Printing is a fixed point: the reparsed model prints the same text.
  CHECK(print_model(reparsed) == text);
}

TEST_CASE("every reference robot survives parse -> print -> parse") {
  const auto files = reference_robot_files();
  REQUIRE(files.size() >= 5);
  for (const auto& file : files) {
    INFO("robot file: " << file.string());
    check_round_trip(load_model(file));
  }
}

TEST_CASE("random models survive print -> parse") {
  std::mt19937 rng(20240611);
  for (int i = 0; i < 500; ++i) {
    INFO("random model #" << i);
    check_round_trip(testing::random_model(rng));
  }
}

TEST_CASE("model equality notices a one-ulp change, so the round trip check is not vacuous") {
  std::mt19937 rng(7);
  testing::RandomModelOptions options;
  options.min_joints = 2;
  const Model model = testing::random_model(rng, options);
  Model changed = model;
  Parameter& p = changed.parameters.front();
  p.nominal = std::nextafter(p.nominal, 1.0);
  CHECK_FALSE(changed == model);
  // and the printed text keeps the difference
  CHECK(parse_model(print_model(changed)) == changed);
  CHECK_FALSE(parse_model(print_model(changed)) == model);
}

TEST_CASE("format_number writes the shortest text that reads back exactly") {
  for (double v : {0.4318, -1.5707963267948966, 1e-7, 2.5e+20, 0.1 + 0.2, 5e-324}) {
    const std::string s = format_number(v);
    INFO(s);
    // Read by the lexer: a model holds no values beyond 1e4 (2.5e20), but
    // the formatter serves measurement files and reports too.
    const std::vector<Token> tokens = tokenize_line(s, "number", 1);
    REQUIRE(tokens.size() == 2);
    CHECK(tokens[0].number == v);
  }
  CHECK(format_number(0.4318) == "0.4318");
  // A negative zero, as -1 * 0 gives it (an exported DH table's Rx0 = -0).
  CHECK(format_number(-0.0) == "0");
  CHECK(format_number(-1.0 * 0.0) == "0");
}

}  // namespace
}  // namespace kinsynth
