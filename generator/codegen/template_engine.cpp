#include "codegen/template_engine.hpp"

#include <set>

#include "codegen/codegen_error.hpp"

namespace kinsynth {
namespace {

bool placeholder_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }

std::string place(std::string_view template_name, std::string_view text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::string(template_name) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

std::string render_template(std::string_view template_name, std::string_view text,
                            const std::map<std::string, std::string>& values) {
  std::string out;
  std::set<std::string> used;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find("{{", pos);
    if (open == std::string_view::npos) break;
    out.append(text.substr(pos, open - pos));
    std::size_t end = open + 2;
    while (end < text.size() && placeholder_char(text[end])) ++end;
    if (end == open + 2 || text.substr(end, 2) != "}}")
      throw CodegenError(place(template_name, text, open) +
                         ": malformed placeholder (expected {{name}} with a-z, 0-9, _)");
    const std::string name(text.substr(open + 2, end - open - 2));
    const auto value = values.find(name);
    if (value == values.end())
      throw CodegenError(place(template_name, text, open) + ": unknown placeholder {{" + name + "}}");
    out += value->second;
    used.insert(name);
    pos = end + 2;
  }
  out.append(text.substr(pos));
  for (const auto& [name, value] : values)
    if (!used.count(name))
      throw CodegenError(std::string(template_name) + ": placeholder {{" + name + "}} has a value but is not used");
  return out;
}

}  // namespace kinsynth
