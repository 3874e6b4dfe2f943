// Reads the model language (.kin files; docs/model-language.md).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "model/model.hpp"
#include "parse/parse_error.hpp"

namespace kinsynth {

// Parses model text; `file` names it in error messages. Throws ParseError.
Model parse_model(std::string_view text, const std::string& file = "<input>");

// Reads and parses a model file. Throws ParseError, also when the file
// cannot be read (line 0).
Model load_model(const std::filesystem::path& path);

}  // namespace kinsynth
