// Declarations with a braced initialiser list, laid out as clang-format
// lays them out (templates/generated.clang-format), so that generated
// headers are formatted without running the tool.
#pragma once

#include <string>
#include <vector>

namespace kinsynth {

// `head + "{a, b, c};"` on one line when it fits the column limit;
// otherwise the items after a line break, with a trailing comma, in the
// columns clang-format chooses for such a list (the fewest columns that
// reach the fewest lines).
// `indent` starts every line, `head` included.
std::string braced_declaration(const std::string& head, const std::vector<std::string>& items,
                               const std::string& indent = "");

// A `//` comment over as many lines as the column limit needs, continuation
// lines starting with `continuation` (after the `//`).
std::string wrapped_comment(const std::string& text, const std::string& continuation);

}  // namespace kinsynth
