// Straight-line C++ from bound definitions: only the definitions that the
// outputs need, in evaluation order, each as `const T name = ...;`, then
// the output assignments. Statements are laid out as clang-format lays them
// out (column limit 120, long sums broken after an operator and aligned
// with the right-hand side), so that the output needs no formatter.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "codegen/cpp_printer.hpp"
#include "symbolic/definition_list.hpp"

namespace kinsynth {

// The column limit of emitted code (templates/generated.clang-format).
inline constexpr std::size_t emitted_column_limit = 120;

struct Assignment {
  std::string target;  // "position[0]"
  GiNaC::ex value;
};

// Assignments emitted together, optionally under a condition such as
// "rotation != nullptr", with raw lines before and after them.
struct OutputBlock {
  std::string condition;
  std::string comment;
  std::vector<std::string> lines_before;
  std::vector<Assignment> assignments;
  std::vector<std::string> lines_after;
};

// Whether `code` contains `pattern` ("params[", "sincos(") where it is not
// the end of a longer identifier (as J_pose_q[ would be for q[).
bool mentions(const std::string& code, const std::string& pattern);

struct EmittedCode {
  std::string text;
  OperationCount count;
};

// `indent + head + expression + ";"` as one line, or, when that exceeds
// the column limit, broken after the `+`/`-` operators of the expression's
// top-level sum, continuation lines aligned with the expression's start.
std::string statement(const std::string& indent, const std::string& head, const std::string& expression);

// The definitions selected by `selected`, as `const T name = value;` (of
// `type`, T by default) with a comment line naming their origin whenever it
// changes.
std::string emit_definitions(const std::vector<symbolic::Definition>& definitions, const std::vector<bool>& selected,
                             const CppPrinter& printer, const std::string& indent, OperationCount& count,
                             const std::string& type = "T");

// The blocks' assignments and raw lines.
std::string emit_blocks(const std::vector<OutputBlock>& blocks, const CppPrinter& printer, const std::string& indent,
                        OperationCount& count);

// The definitions (of `definitions`) that the blocks' values depend on,
// directly or through other definitions.
std::vector<bool> needed_definitions(const std::vector<symbolic::Definition>& definitions,
                                     const std::vector<OutputBlock>& blocks);

}  // namespace kinsynth
