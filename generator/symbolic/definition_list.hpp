// An ordered list of named intermediate results ("temporaries"): the form
// in which the symbolic kinematics stays tractable. Each frame entry of the
// chain is bound to a symbol as soon as it is computed, so that no product
// of factors is ever expanded into one large expression; later definitions
// refer to earlier ones by symbol.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace kinsynth::symbolic {

struct Definition {
  GiNaC::symbol symbol;
  GiNaC::ex value;     // in the inputs and in symbols of earlier definitions
  std::string origin;  // what produced it, e.g. "Rz(q1)", for comments in emitted code
};

// A number, a symbol or a number times a symbol: cheaper to repeat than to
// bind to a name.
bool is_trivial(const GiNaC::ex& e);

class DefinitionList {
 public:
  // Binds a non-trivial `value` to a new symbol called `name` (made unique by
  // a suffix when taken) and returns that symbol; returns a trivial value
  // itself.
  GiNaC::ex bind(const std::string& name, const GiNaC::ex& value, const std::string& origin);
  // Binds unconditionally, also a trivial value.
  GiNaC::symbol bind_always(const std::string& name, const GiNaC::ex& value, const std::string& origin);
  // Registers an input symbol's name so that no definition takes it.
  void reserve_name(const std::string& name);

  const std::vector<Definition>& definitions() const { return definitions_; }
  // Index of the definition bound to `s`, or -1 for an input symbol.
  int index_of(const GiNaC::symbol& s) const;

 private:
  std::string unique_name(const std::string& name);

  std::vector<Definition> definitions_;
  std::map<std::string, int> name_uses_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index_;
};

// The symbols occurring in `e`, each once.
std::vector<GiNaC::symbol> symbols_of(const GiNaC::ex& e);

}  // namespace kinsynth::symbolic
