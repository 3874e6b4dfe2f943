// The examples in docs/model-language.md are model files that parse, so the
// document cannot drift away from the parser unnoticed.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "parse/parser.hpp"

namespace kinsynth {
namespace {

// The fenced blocks without a language tag (the grammar is tagged ebnf).
std::vector<std::string> untagged_code_blocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  std::istringstream in(markdown);
  std::string line, current;
  bool inside = false, tagged = false;
  while (std::getline(in, line)) {
    if (line.starts_with("```")) {
      if (inside && !tagged) blocks.push_back(current);
      tagged = !inside && line.size() > 3;
      inside = !inside;
      current.clear();
    } else if (inside) {
      current += line + "\n";
    }
  }
  return blocks;
}

TEST_CASE("every example of the model-language document parses") {
  std::ifstream file(std::string(KINSYNTH_SOURCE_DIR) + "/docs/model-language.md");
  REQUIRE(file.good());
  std::ostringstream text;
  text << file.rdbuf();
  const auto examples = untagged_code_blocks(text.str());
  CHECK(examples.size() >= 6);
  for (const std::string& example : examples) {
    INFO(example);
    CHECK_NOTHROW(parse_model(example, "docs/model-language.md example"));
  }
}

TEST_CASE("the document's PUMA-560 example is the shipped model file's table") {
  std::ifstream file(std::string(KINSYNTH_SOURCE_DIR) + "/docs/model-language.md");
  std::ostringstream text;
  text << file.rdbuf();
  for (const std::string& example : untagged_code_blocks(text.str())) {
    if (!example.starts_with("robot puma560")) continue;
    const Model documented = parse_model(example);
    const Model shipped = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
    CHECK(documented.factors == shipped.factors);
    CHECK(documented.parameters == shipped.parameters);
    return;
  }
  FAIL("no PUMA-560 example in the document");
}

}  // namespace
}  // namespace kinsynth
