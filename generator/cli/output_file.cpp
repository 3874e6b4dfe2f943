#include "cli/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "cli/command_error.hpp"
#include "error/error.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {
namespace {

std::string os_reason() { return std::strerror(errno); }

// The file a write to `path` must replace: the target of a symbolic link,
// so that the link survives.
std::filesystem::path write_target(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_symlink(path, ec)) {
    const auto target = std::filesystem::weakly_canonical(path, ec);
    if (!ec) return target;
  }
  return path;
}

// Permissions for the new file: those of the file it replaces, or what the
// process's umask allows for a new one.
mode_t new_file_mode(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Writes to a temporary file beside `path`, flushes it to disk and renames it
// over `path`: a reader sees the old file or the new one, never a part, and
// an interrupted or failed write (a full disk) leaves the old file intact.
void write_atomically(const std::filesystem::path& requested, const std::string& text) {
  const std::filesystem::path path = write_target(requested);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CommandError("cannot write '" + requested.string() + "': it is a directory");
  if (std::filesystem::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw CommandError("cannot write '" + requested.string() + "': " + os_reason());
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    throw CommandError("cannot write '" + requested.string() + "': cannot create a file in '" + dir.string() +
                       "': " + os_reason());
  const auto fail = [&](const std::string& what) {
    const std::string reason = os_reason();
    ::close(fd);
    ::unlink(temp.c_str());
    throw CommandError("writing '" + requested.string() + "' failed (" + what + "): " + reason +
                       "; the previous file, if any, is unchanged");
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write");
    written += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, new_file_mode(path)) != 0) fail("permissions");
  if (::fsync(fd) != 0) fail("flush");
  if (::close(fd) != 0) {
    const std::string reason = os_reason();
    ::unlink(temp.c_str());
    throw CommandError("writing '" + requested.string() + "' failed: " + reason);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = os_reason();
    ::unlink(temp.c_str());
    throw CommandError("cannot replace '" + requested.string() + "': " + reason);
  }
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
  write_atomically(path, text);
}

void write_output_or_print(const std::string& path, const std::string& text, bool force, std::string_view what) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  write_output_file(path, text, force);
  std::cerr << "wrote " << what << " to " << path << "\n";
}

void write_generated_file(const std::filesystem::path& path, const std::string& text, bool force,
                          std::string_view marker) {
  if (std::filesystem::exists(path) && !force && !first_line_starts_with(path, marker))
    throw CommandError("refusing to overwrite '" + path.string() +
                       "': it was not written by kinsynth (no generated-file preamble); use --force to replace it");
  write_atomically(path, text);
}

void require_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& options) {
  for (std::size_t i = 0; i < options.size(); ++i) {
    for (std::size_t j = i + 1; j < options.size(); ++j) {
      const auto& [flag_a, file_a] = options[i];
      const auto& [flag_b, file_b] = options[j];
      if (file_a.empty() || file_b.empty()) continue;
      std::error_code ec_a, ec_b;
      const auto a = std::filesystem::weakly_canonical(file_a, ec_a);
      const auto b = std::filesystem::weakly_canonical(file_b, ec_b);
      if ((!ec_a && !ec_b && a == b) || file_a == file_b)
        throw CommandError(flag_a + " and " + flag_b + " name the same file '" + file_a +
                           "'; the second write would replace the first");
    }
  }
}

void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir) {
  write_report_directory(report, dir, std::cout);
}

void write_report_directory(const HtmlReport& report, const std::filesystem::path& dir, std::ostream& note) {
  try {
    report.write(dir);
  } catch (const Error& e) {
    throw CommandError(std::string("--report: ") + e.what(), {.option = "--report", .value = dir.string()});
  }
  note << "wrote the report " << (dir / "index.html").string() << "\n";
}

}  // namespace kinsynth::cli
