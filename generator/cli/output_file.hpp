// Writing files a user asked for without destroying ones they already have.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kinsynth {
class HtmlReport;
}

namespace kinsynth::cli {

// Writes the HTML report of --report DIR (index.html, report.json, figures)
// and says where on `note` (stdout, unless stdout carries JSON); CommandError
// when it cannot be written.
void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir);
void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir, std::ostream& note);

// Writes `text` to `path` atomically: to a temporary file in the same
// directory, flushed to disk, then renamed over `path` (through a symbolic
// link to its target), so that a failure or a kill leaves the previous file
// whole. An existing file is replaced only with `force`; otherwise
// CommandError names the file and the flag that allows it. A read-only file
// or directory is refused with the operating system's reason.
void write_output_file(const std::filesystem::path& path, const std::string& text, bool force);

// A command whose output is a file of its own (a model, a report): `text`
// to standard output when `path` is empty, else written as
// write_output_file does, saying so on standard error (standard output may
// be piped on).
void write_output_or_print(const std::string& path, const std::string& text, bool force, std::string_view what);

// The same for generated code: an existing file is also replaced when its
// first line begins with `marker`, i.e. when kinsynth wrote it.
void write_generated_file(const std::filesystem::path& path, const std::string& text, bool force,
                          std::string_view marker);

// Throws CommandError when two of the (option, file) pairs name the same
// file (empty files are not given and never clash).
void require_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& options);

}  // namespace kinsynth::cli
