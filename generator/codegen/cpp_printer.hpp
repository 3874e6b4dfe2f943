// Prints GiNaC expressions as C++ in a scalar type T, deterministically.
//
// GiNaC orders the operands of sums and products by hash values that can
// differ between runs, so its own printing is not stable. This printer
// sorts operands by their printed text, which depends only on the
// expression, so the same expression prints the same bytes on every run.
#pragma once

#include <map>
#include <string>

#include <ginac/ginac.h>

namespace kinsynth {

struct OperationCount {
  int additions = 0;  // additions, subtractions and negations
  int multiplications = 0;
  int trig_calls = 0;  // sin and cos
  OperationCount& operator+=(const OperationCount& o);
  // "12 sin/cos, 150 multiplications, 98 additions"
  std::string describe() const;
};

class CppPrinter {
 public:
  // `input_text` maps input symbols to their C++ form ("q[0]"); other
  // symbols print by name.
  explicit CppPrinter(std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> input_text);
  // Throws CodegenError for an expression outside sums, products, positive
  // integer powers, numbers, symbols, sin and cos.
  std::string print(const GiNaC::ex& e, OperationCount& count) const;

 private:
  struct Term {
    bool negative = false;
    std::string magnitude;
  };
  Term term(const GiNaC::ex& e, OperationCount& count) const;
  std::string factor(const GiNaC::ex& e, OperationCount& count) const;

  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> input_text_;
};

// A double as a C++ literal in T: "T(0.4318)", shortest round-trip digits.
std::string scalar_literal(double v);
// format_number() as a C++ double literal: "0.25", "90.0" (never an integer).
std::string shortest_decimal(double v);

}  // namespace kinsynth
