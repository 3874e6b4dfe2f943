// The one notation of factors and chains (model/notation.hpp) that reports,
// commands and generated code share: labels as the paper writes them, the
// chain with its blocks and fixed marks, numbers as written in a model file.
#include <doctest/doctest.h>

#include "model/notation.hpp"
#include "parse/parser.hpp"

namespace kinsynth {
namespace {

TEST_CASE("factor labels: joints with their variable, parameters by name, constants by value") {
  const Model m = parse_model("chain Rx(-0.25) Rz(q1) [Tx Ty°]_1 Ty(q2) Rx(90)\n");
  REQUIRE(m.factors.size() == 6);
  std::vector<std::string> labels;
  for (const Factor& f : m.factors) labels.push_back(factor_label(m, f));
  CHECK(labels == std::vector<std::string>{"Rx(-0.25)", "Rz(q1)", "Tx1", "Ty1(fixed)", "Ty(q2)", "Rx(90)"});
}

TEST_CASE("the chain in the paper's notation groups blocks and marks fixed terms") {
  const Model m = parse_model("chain [Tx Ty Tz]_0 Rz(q1)° [Tx° Rx]_1 Rz(q2) [Ty Rx]_2° Tz(0.5)\n");
  CHECK(format_chain(m) == "[Tx Ty Tz]_0 Rz(q1)\xC2\xB0 [Tx\xC2\xB0 Rx]_1 Rz(q2) [Ty Rx]_2\xC2\xB0 Tz(0.5)");
  // What it writes is the model language: it reads back to the same chain.
  CHECK(format_chain(parse_model("chain " + format_chain(m) + "\n")) == format_chain(m));
}

}  // namespace
}  // namespace kinsynth
