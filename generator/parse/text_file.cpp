#include "parse/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

#include "parse/parse_error.hpp"

namespace kinsynth {

std::string read_text_file(const std::filesystem::path& path, const std::string& what, std::size_t limit) {
  const auto fail = [&](const std::string& message) -> ParseError {
    return ParseError({path.string(), 0, 0}, message);
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw fail("is a directory, not a " + what);
  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw fail("cannot open the " + what + ": " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get());
    if (n > 0) {
      if (text.size() + n > limit)
        throw fail("the " + what + " is larger than the limit of " +
                   (limit % (1 << 20) == 0 ? std::to_string(limit >> 20) + " MiB" : std::to_string(limit) + " bytes"));
      text.append(buffer, n);
    }
    if (n < sizeof buffer) {
      if (std::ferror(file.get())) throw fail("cannot read the " + what + ": " + std::strerror(errno));
      break;
    }
  }
  return text;
}

}  // namespace kinsynth
