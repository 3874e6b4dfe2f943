#include "codegen/straight_line_code.hpp"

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

std::string emit_definitions(const std::vector<symbolic::Definition>& definitions, const std::vector<bool>& selected,
                             const CppPrinter& printer, const std::string& indent, OperationCount& count) {
  std::string text;
  std::string origin;
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    if (!selected[i]) continue;
    const symbolic::Definition& d = definitions[i];
    if (d.origin != origin) {
      text += indent + "// " + d.origin + "\n";
      origin = d.origin;
    }
    text += indent + "const T " + d.symbol.get_name() + " = " + printer.print(d.value, count) + ";\n";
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
    for (const Assignment& a : b.assignments) text += inner + a.target + " = " + printer.print(a.value, count) + ";\n";
    for (const std::string& line : b.lines_after) text += inner + line + "\n";
    if (!b.condition.empty()) text += indent + "}\n";
  }
  return text;
}

EmittedCode emit_straight_line(const std::vector<symbolic::Definition>& definitions,
                               const std::vector<OutputBlock>& blocks, const CppPrinter& printer,
                               const std::string& indent) {
  EmittedCode out;
  out.text = emit_definitions(definitions, needed_definitions(definitions, blocks), printer, indent, out.count);
  out.text += emit_blocks(blocks, printer, indent, out.count);
  return out;
}

}  // namespace kinsynth
