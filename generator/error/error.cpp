#include "error/error.hpp"

#include <utility>

namespace kinsynth {

Error::Error(const std::string& message, ErrorPlace place) : std::runtime_error(message), place_(std::move(place)) {}

std::string Error::diagnostic() const { return std::string("kinsynth: error: ") + what(); }

}  // namespace kinsynth
