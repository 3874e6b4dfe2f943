#include "error/internal_error.hpp"

#include <string_view>

namespace kinsynth {
namespace {

// The path from the source tree's "generator/" on (the compiler may give an
// absolute path of the build machine).
std::string_view source_path(std::string_view file) {
  const std::size_t at = file.rfind("generator/");
  return at == std::string_view::npos ? file : file.substr(at);
}

std::string internal_message(const std::string& condition, const std::string& message,
                             const SourcePlace& where) {
  return "internal error at " + std::string(source_path(where.file)) + ":" + std::to_string(where.line) + " in " +
         where.function + ": " + message + " (" + condition + " does not hold)";
}

}  // namespace

InternalError::InternalError(const std::string& condition, const std::string& message, SourcePlace where)
    : Error(internal_message(condition, message, where)), where_(where) {}

std::string InternalError::diagnostic() const {
  return std::string("kinsynth: ") + what() + "; please report this, with the command that caused it";
}

}  // namespace kinsynth
