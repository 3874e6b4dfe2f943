#include "codegen/cpp_printer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "codegen/codegen_error.hpp"
#include "model/notation.hpp"

namespace kinsynth {

OperationCount& OperationCount::operator+=(const OperationCount& o) {
  additions += o.additions;
  multiplications += o.multiplications;
  trig_calls += o.trig_calls;
  return *this;
}

std::string OperationCount::describe() const {
  return std::to_string(trig_calls) + " sin/cos, " + std::to_string(multiplications) + " multiplications, " +
         std::to_string(additions) + " additions";
}

std::string shortest_decimal(double v) {
  std::string text = format_number(v);
  // An integral value still reads as a floating literal.
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string scalar_literal(double v) { return "T(" + shortest_decimal(v) + ")"; }

CppPrinter::CppPrinter(std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> input_text)
    : input_text_(std::move(input_text)) {}

namespace {

double to_double(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e).to_double(); }

[[noreturn]] void unsupported(const GiNaC::ex& e) {
  std::ostringstream text;
  text << "cannot emit C++ for the expression " << e;
  throw CodegenError(text.str());
}

}  // namespace

// A factor of a product: anything but a sum prints bare; a sum gets
// parentheses.
std::string CppPrinter::factor(const GiNaC::ex& e, OperationCount& count) const {
  if (GiNaC::is_a<GiNaC::add>(e)) return "(" + print(e, count) + ")";
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const double v = to_double(e);
    return v < 0 ? "(" + scalar_literal(v) + ")" : scalar_literal(v);
  }
  const Term t = term(e, count);
  if (t.negative) {
    ++count.additions;
    return "(-" + t.magnitude + ")";
  }
  return t.magnitude;
}

CppPrinter::Term CppPrinter::term(const GiNaC::ex& e, OperationCount& count) const {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const double v = to_double(e);
    return {v < 0, scalar_literal(std::abs(v))};
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto it = input_text_.find(e);
    return {false, it != input_text_.end() ? it->second : GiNaC::ex_to<GiNaC::symbol>(e).get_name()};
  }
  if (GiNaC::is_a<GiNaC::add>(e)) return {false, "(" + print(e, count) + ")"};
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if ((name != "sin" && name != "cos") || e.nops() != 1) unsupported(e);
    ++count.trig_calls;
    return {false, name + "(" + print(e.op(0), count) + ")"};
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex exponent = e.op(1);
    if (!exponent.info(GiNaC::info_flags::posint)) unsupported(e);
    const long n = GiNaC::ex_to<GiNaC::numeric>(exponent).to_long();
    const std::string base = factor(e.op(0), count);
    std::string text = base;
    for (long i = 1; i < n; ++i) text += " * " + base;
    count.multiplications += static_cast<int>(n - 1);
    return {false, text};
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double coefficient = 1.0;
    std::vector<std::string> factors;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      if (GiNaC::is_a<GiNaC::numeric>(e.op(i)))
        coefficient *= to_double(e.op(i));
      else
        factors.push_back(factor(e.op(i), count));
    }
    std::sort(factors.begin(), factors.end());
    if (std::abs(coefficient) != 1.0) factors.insert(factors.begin(), scalar_literal(std::abs(coefficient)));
    if (factors.empty()) factors.push_back(scalar_literal(1.0));
    std::string text = factors.front();
    for (std::size_t i = 1; i < factors.size(); ++i) text += " * " + factors[i];
    count.multiplications += static_cast<int>(factors.size() - 1);
    return {coefficient < 0, text};
  }
  unsupported(e);
}

std::string CppPrinter::print(const GiNaC::ex& e, OperationCount& count) const {
  if (!GiNaC::is_a<GiNaC::add>(e)) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return scalar_literal(to_double(e));
    const Term t = term(e, count);
    if (t.negative) ++count.additions;
    return t.negative ? "-" + t.magnitude : t.magnitude;
  }
  std::vector<Term> terms;
  for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(term(e.op(i), count));
  // Positive terms first, so that a sum rarely starts with a negation; then
  // by text, which is what makes the order independent of GiNaC's.
  std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
    if (a.negative != b.negative) return !a.negative;
    return a.magnitude < b.magnitude;
  });
  std::string text = (terms.front().negative ? "-" : "") + terms.front().magnitude;
  if (terms.front().negative) ++count.additions;
  for (std::size_t i = 1; i < terms.size(); ++i) text += (terms[i].negative ? " - " : " + ") + terms[i].magnitude;
  count.additions += static_cast<int>(terms.size() - 1);
  return text;
}

}  // namespace kinsynth
