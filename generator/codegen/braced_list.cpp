#include "codegen/braced_list.hpp"

#include <algorithm>

#include "codegen/straight_line_code.hpp"

namespace kinsynth {
namespace {

struct ColumnFormat {
  std::size_t columns = 1;
  std::size_t line_count = 1;
  std::size_t total_width = 0;
  std::vector<std::size_t> sizes;
};

// clang-format's column layouts of a list whose items (comma included)
// have the given lengths, in increasing number of columns.
std::vector<ColumnFormat> column_formats(const std::vector<std::size_t>& lengths) {
  std::vector<ColumnFormat> formats;
  const std::size_t max_items = emitted_column_limit / 3;
  for (std::size_t columns = 1; columns <= max_items; ++columns) {
    ColumnFormat format;
    format.columns = columns;
    format.sizes.assign(columns, 0);
    std::vector<std::size_t> smallest(columns, emitted_column_limit);
    bool has_full_row = false;
    std::size_t column = 0;
    for (std::size_t length : lengths) {
      if (column == columns) {
        ++format.line_count;
        column = 0;
      }
      if (column == columns - 1) has_full_row = true;
      format.sizes[column] = std::max(format.sizes[column], length);
      smallest[column] = std::min(smallest[column], length);
      ++column;
    }
    if (!has_full_row) break;
    format.total_width = columns - 1;
    for (std::size_t size : format.sizes) format.total_width += size;
    bool ragged = false;
    for (std::size_t c = 0; c + 1 < columns; ++c)
      if (format.sizes[c] - smallest[c] > 10) ragged = true;
    if (ragged) continue;
    if (format.total_width > emitted_column_limit && columns > 1) continue;
    formats.push_back(format);
  }
  return formats;
}

}  // namespace

std::string braced_declaration(const std::string& head, const std::vector<std::string>& items,
                               const std::string& outer_indent) {
  std::string one_line = outer_indent + head + "{";
  for (std::size_t i = 0; i < items.size(); ++i) one_line += (i == 0 ? "" : ", ") + items[i];
  one_line += "};";
  if (one_line.size() <= emitted_column_limit) return one_line + "\n";

  const std::string indent = outer_indent + "    ";
  std::vector<std::size_t> lengths;
  for (const std::string& item : items) lengths.push_back(item.size() + 1);
  // clang-format lays out lists of fewer than 5 items one per line.
  const std::vector<ColumnFormat> formats = items.size() < 5 ? std::vector<ColumnFormat>{} : column_formats(lengths);
  const ColumnFormat* best = nullptr;
  for (auto it = formats.rbegin(); it != formats.rend(); ++it) {
    if (it->total_width <= emitted_column_limit - indent.size() || it->columns == 1) {
      if (best != nullptr && it->line_count > best->line_count) break;
      best = &*it;
    }
  }
  const std::size_t columns = best != nullptr ? best->columns : 1;
  std::string text = outer_indent + head + "{\n";
  for (std::size_t i = 0; i < items.size(); i += columns) {
    std::string line = indent;
    for (std::size_t c = 0; c < columns && i + c < items.size(); ++c) {
      const std::string item = items[i + c] + ",";
      line += item;
      if (c + 1 < columns && i + c + 1 < items.size()) line += std::string(best->sizes[c] - item.size() + 1, ' ');
    }
    text += line + "\n";
  }
  return text + outer_indent + "};\n";
}

std::string wrapped_comment(const std::string& text, const std::string& continuation) {
  std::string out, line = "//";
  std::size_t start = 0;
  bool first = true;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!first && line.size() + 1 + word.size() > emitted_column_limit) {
      out += line + "\n";
      line = "//" + continuation + word;
    } else {
      line += (first ? "" : " ") + word;
    }
    first = false;
    start = end + 1;
  }
  return out + line + "\n";
}

}  // namespace kinsynth
