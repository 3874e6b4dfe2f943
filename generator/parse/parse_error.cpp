#include "parse/parse_error.hpp"

namespace kinsynth {

ParseError::ParseError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.file +
                         (where.line > 0 ? ":" + std::to_string(where.line) + ":" + std::to_string(where.column) : "") +
                         ": error: " + message),
      where_(std::move(where)),
      message_(message) {}

}  // namespace kinsynth
