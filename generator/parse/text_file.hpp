// Reading an input file whole, with the checks every reader needs: the path
// is a regular file (or a stream such as a pipe), it can be opened, and it
// is not larger than a stated limit.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace kinsynth {

// The largest input file kinsynth reads: 64 MiB, far above any model or
// measurement file (a million measurements of a 7-joint arm take ~100 bytes
// a line), and small enough that an accidental `/dev/zero` or a huge file
// fails quickly instead of exhausting memory.
inline constexpr std::size_t max_input_file_bytes = std::size_t{64} << 20;

// The file's contents. `what` names the file's role in messages ("model
// file"). Throws ParseError without a line (its message reads
// "path: error: ...") for a directory, a file that cannot be opened or read
// (with the operating system's reason) and a file larger than `limit`.
std::string read_text_file(const std::filesystem::path& path, const std::string& what,
                           std::size_t limit = max_input_file_bytes);

}  // namespace kinsynth
