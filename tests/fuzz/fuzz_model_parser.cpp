// libFuzzer target: any bytes given to the model parser either parse or are
// refused with a ParseError that has a place; nothing else may escape, and
// nothing may crash, leak or read out of bounds (AddressSanitizer).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "parse/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const kinsynth::Model model = kinsynth::parse_model(text, "fuzz.kin");
    if (model.factors.empty()) std::abort();  // the parser promises at least one factor
  } catch (const kinsynth::ParseError& e) {
    if (e.where().line < 1 || e.where().column < 1) std::abort();  // an error in text has a place
  }
  return 0;
}
