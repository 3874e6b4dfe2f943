// Symbolic derivatives through a list of definitions (the chain rule in
// forward mode), so that derivatives of the bound frame entries stay as
// short as the entries themselves. A test reference: the generated code
// takes its Jacobians from differential transforms, and these derivatives
// check that the symbolic chain agrees with them.
#pragma once

#include <map>
#include <string>

#include <ginac/ginac.h>

#include "symbolic/definition_list.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace kinsynth::symbolic {

// d/d(input) of expressions over the chain's symbols, where `input` is a
// joint or parameter symbol. Each non-zero, non-trivial derivative of a
// definition is bound once in `derivatives()` as d_<name>_<input>; sines and
// cosines differentiate into the chain's own s_ and c_ symbols.
class ChainDerivative {
 public:
  ChainDerivative(const SymbolicChain& chain, const GiNaC::symbol& input);

  // The total derivative of `e`, in the chain's symbols and derivatives().
  GiNaC::ex of(const GiNaC::ex& e) const;
  const DefinitionList& derivatives() const { return derivatives_; }

 private:
  GiNaC::ex partial_sum(const GiNaC::ex& e) const;

  const SymbolicChain& chain_;
  GiNaC::symbol input_;
  GiNaC::exmap trig_back_;  // cos(angle) -> c_..., sin(angle) -> s_...
  DefinitionList derivatives_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> derivative_of_;  // definition symbol -> derivative
};

}  // namespace kinsynth::symbolic
