// libFuzzer target: every model the parser accepts prints to text that
// parses back to the same model, parse(print(m)) == m, and prints the same
// again. A mismatch aborts, so libFuzzer keeps the input that shows it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "parse/parser.hpp"
#include "io/printer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kinsynth::Model model;
  try {
    model = kinsynth::parse_model(text, "fuzz.kin");
  } catch (const kinsynth::ParseError&) {
    return 0;  // refused input has nothing to round-trip
  }
  const std::string printed = kinsynth::print_model(model);
  kinsynth::Model back;
  try {
    back = kinsynth::parse_model(printed, "printed.kin");
  } catch (const kinsynth::ParseError& e) {
    std::fprintf(stderr, "printed model does not parse: %s\n--- printed:\n%s\n", e.what(), printed.c_str());
    std::abort();
  }
  if (!(back == model) || kinsynth::print_model(back) != printed) {
    std::fprintf(stderr, "round trip changed the model\n--- printed:\n%s\n--- reprinted:\n%s\n", printed.c_str(),
                 kinsynth::print_model(back).c_str());
    std::abort();
  }
  return 0;
}
