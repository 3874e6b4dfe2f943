#include "parse/parse_error.hpp"

namespace kinsynth {

ParseError::ParseError(SourceLocation where, const std::string& message)
    : Error(where.file + (where.line > 0 ? ":" + std::to_string(where.line) + ":" + std::to_string(where.column) : "") +
                ": error: " + message,
            ErrorPlace{.file = where.file, .line = where.line, .column = where.column}),
      where_(std::move(where)),
      message_(message) {}

}  // namespace kinsynth
