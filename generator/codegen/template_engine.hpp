// Fills the named placeholders {{name}} of a template file. Templates hold
// no logic: every decision is made in C++ and arrives as placeholder text.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace kinsynth {

// Replaces each {{name}} of `text` with values.at(name). Throws CodegenError
// naming template:line:column for a placeholder without a value or a
// malformed one, and naming the value for a value that no placeholder uses.
std::string render_template(std::string_view template_name, std::string_view text,
                            const std::map<std::string, std::string>& values);

}  // namespace kinsynth
