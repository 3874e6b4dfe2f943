// Writing files a user asked for without destroying ones they already have.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

namespace kinsynth {
class HtmlReport;
}

namespace kinsynth::cli {

// Writes the HTML report of --report DIR (index.html, report.json, figures)
// and says where on `note` (stdout, unless stdout carries JSON); CommandError
// when it cannot be written.
void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir);
void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir, std::ostream& note);

// Writes `text` to `path`. An existing file is replaced only with `force`;
// otherwise CommandError names the file and the flag that allows it.
void write_output_file(const std::filesystem::path& path, const std::string& text, bool force);

// The same for generated code: an existing file is also replaced when its
// first line begins with `marker`, i.e. when kinsynth wrote it.
void write_generated_file(const std::filesystem::path& path, const std::string& text, bool force,
                          std::string_view marker);

}  // namespace kinsynth::cli
