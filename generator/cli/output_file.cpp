#include "cli/output_file.hpp"

#include <fstream>

#include "cli/command_error.hpp"

namespace kinsynth::cli {

void write_output_file(const std::filesystem::path& path, const std::string& text, bool force) {
  if (std::filesystem::exists(path) && !force)
    throw CommandError("'" + path.string() + "' exists; pass --force to replace it");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw CommandError("cannot write '" + path.string() + "'");
  out << text;
  if (!out.flush()) throw CommandError("writing '" + path.string() + "' failed");
}

}  // namespace kinsynth::cli
