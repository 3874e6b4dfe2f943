// Templates: every placeholder needs a value and every value a placeholder.
#include <doctest/doctest.h>

#include <string>

#include "codegen/codegen_error.hpp"
#include "codegen/embedded_templates.hpp"
#include "codegen/template_engine.hpp"

namespace kinsynth {
namespace {

std::string error_of(std::string_view text, const std::map<std::string, std::string>& values) {
  try {
    render_template("t.in", text, values);
  } catch (const CodegenError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("placeholders are replaced by their values") {
  CHECK(render_template("t.in", "a {{x}} b {{y_2}} {{x}}", {{"x", "1"}, {"y_2", "two"}}) == "a 1 b two 1");
}

TEST_CASE("an unknown placeholder is an error with its place") {
  CHECK(error_of("line one\n  {{nope}}", {}) == "t.in:2:3: unknown placeholder {{nope}}");
}

TEST_CASE("an unused value is an error") {
  CHECK(error_of("{{x}}", {{"x", "1"}, {"spare", "2"}}) == "t.in: placeholder {{spare}} has a value but is not used");
}

TEST_CASE("a malformed placeholder is an error") {
  CHECK(error_of("x {{Bad}}", {}).rfind("t.in:1:3: malformed placeholder", 0) == 0);
  CHECK(error_of("x {{open", {}).rfind("t.in:1:3: malformed placeholder", 0) == 0);
}

TEST_CASE("the header template is compiled in, and an unknown template is an error") {
  CHECK(template_text("model_header.hpp.in").find("{{evaluate_body}}") != std::string_view::npos);
  CHECK_THROWS_AS(template_text("missing.in"), CodegenError);
}

}  // namespace
}  // namespace kinsynth
