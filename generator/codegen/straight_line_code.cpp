#include "codegen/straight_line_code.hpp"

#include <cctype>
#include <map>

namespace kinsynth {

std::vector<bool> needed_definitions(const std::vector<symbolic::Definition>& definitions,
                                     const std::vector<OutputBlock>& blocks) {
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index;
  for (std::size_t i = 0; i < definitions.size(); ++i) index[definitions[i].symbol] = i;
  std::vector<bool> needed(definitions.size(), false);
  const auto mark = [&](const GiNaC::ex& e) {
    for (const GiNaC::symbol& s : symbolic::symbols_of(e)) {
      const auto it = index.find(s);
      if (it != index.end()) needed[it->second] = true;
    }
  };
  for (const OutputBlock& b : blocks)
    for (const Assignment& a : b.assignments) mark(a.value);
  // Definitions refer only to earlier ones, so one backward pass closes the set.
  for (std::size_t i = definitions.size(); i-- > 0;)
    if (needed[i]) mark(definitions[i].value);
  return needed;
}

bool mentions(const std::string& code, const std::string& pattern) {
  for (std::size_t at = code.find(pattern); at != std::string::npos; at = code.find(pattern, at + 1)) {
    const char before = at == 0 ? ' ' : code[at - 1];
    if (!(std::isalnum(static_cast<unsigned char>(before)) || before == '_')) return true;
  }
  return false;
}

std::string statement(const std::string& indent, const std::string& head, const std::string& expression) {
  const std::string line = indent + head + expression + ";";
  if (line.size() <= emitted_column_limit) return line + "\n";
  // Split the expression at its top-level " + " and " - " (outside any
  // parentheses), keeping each operator at the end of its piece.
  std::vector<std::string> pieces;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i + 2 < expression.size(); ++i) {
    const char c = expression[i];
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (depth == 0 && c == ' ' && (expression[i + 1] == '+' || expression[i + 1] == '-') && expression[i + 2] == ' ') {
      pieces.push_back(expression.substr(start, i + 2 - start));
      start = i + 3;
      i += 2;
    }
  }
  pieces.push_back(expression.substr(start) + ";");
  const std::string continuation(indent.size() + head.size(), ' ');
  std::string text = indent + head;
  std::size_t column = text.size();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::string separator = i == 0 || column == continuation.size() ? "" : " ";
    if (i > 0 && column + separator.size() + pieces[i].size() > emitted_column_limit) {
      text += "\n" + continuation;
      column = continuation.size();
      text += pieces[i];
      column += pieces[i].size();
      continue;
    }
    text += separator + pieces[i];
    column += separator.size() + pieces[i].size();
  }
  return text + "\n";
}

std::string emit_definitions(const std::vector<symbolic::Definition>& definitions, const std::vector<bool>& selected,
                             const CppPrinter& printer, const std::string& indent, OperationCount& count,
                             const std::string& type) {
  std::string text;
  std::string origin;
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    if (!selected[i]) continue;
    const symbolic::Definition& d = definitions[i];
    if (d.origin != origin) {
      text += indent + "// " + d.origin + "\n";
      origin = d.origin;
    }
    text += statement(indent, "const " + type + " " + d.symbol.get_name() + " = ", printer.print(d.value, count));
  }
  return text;
}

std::string emit_blocks(const std::vector<OutputBlock>& blocks, const CppPrinter& printer, const std::string& indent,
                        OperationCount& count) {
  std::string text;
  for (const OutputBlock& b : blocks) {
    std::string inner = indent;
    if (!b.comment.empty()) text += indent + "// " + b.comment + "\n";
    if (!b.condition.empty()) {
      text += indent + "if (" + b.condition + ") {\n";
      inner += "  ";
    }
    for (const std::string& line : b.lines_before) text += inner + line + "\n";
    for (const Assignment& a : b.assignments) text += statement(inner, a.target + " = ", printer.print(a.value, count));
    for (const std::string& line : b.lines_after) text += inner + line + "\n";
    if (!b.condition.empty()) text += indent + "}\n";
  }
  return text;
}

}  // namespace kinsynth
