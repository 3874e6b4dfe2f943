#include "cli/output_file.hpp"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include "cli/command_error.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw CommandError("cannot write '" + path.string() + "'");
  out << text;
  if (!out.flush()) throw CommandError("writing '" + path.string() + "' failed");
}

bool first_line_starts_with(const std::filesystem::path& path, std::string_view marker) {
  std::ifstream in(path);
  std::string first_line;
  std::getline(in, first_line);
  return std::string_view(first_line).starts_with(marker);
}

}  // namespace

void write_output_file(const std::filesystem::path& path, const std::string& text, bool force) {
  if (std::filesystem::exists(path) && !force)
    throw CommandError("'" + path.string() + "' exists; pass --force to replace it");
  write(path, text);
}

void write_generated_file(const std::filesystem::path& path, const std::string& text, bool force,
                          std::string_view marker) {
  if (std::filesystem::exists(path) && !force && !first_line_starts_with(path, marker))
    throw CommandError("refusing to overwrite '" + path.string() +
                       "': it was not written by kinsynth (no generated-file preamble); use --force to replace it");
  write(path, text);
}

void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir) {
  write_report_directory(report, dir, std::cout);
}

void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir, std::ostream& note) {
  try {
    report.write(dir);
  } catch (const std::runtime_error& e) {
    throw CommandError(std::string("--report: ") + e.what());
  }
  note << "wrote the report " << (dir / "index.html").string() << "\n";
}

}  // namespace kinsynth::cli
