#include "support/chain_derivative.hpp"

namespace kinsynth::symbolic {

ChainDerivative::ChainDerivative(const SymbolicChain& chain, const GiNaC::symbol& input)
    : chain_(chain), input_(input) {
  for (const TrigDefinition& t : chain.trig) {
    trig_back_[GiNaC::cos(t.angle)] = t.cosine;
    trig_back_[GiNaC::sin(t.angle)] = t.sine;
  }
  for (const Definition& d : chain.definitions.definitions()) derivatives_.reserve_name(d.symbol.get_name());
  // One pass in evaluation order: each definition's derivative needs only
  // those of earlier definitions.
  for (const Definition& d : chain.definitions.definitions()) {
    const GiNaC::ex derivative = partial_sum(d.value);
    if (derivative.is_zero()) continue;
    derivative_of_[d.symbol] =
        derivatives_.bind("d_" + d.symbol.get_name() + "_" + input.get_name(), derivative, d.origin);
  }
}

GiNaC::ex ChainDerivative::partial_sum(const GiNaC::ex& e) const {
  GiNaC::ex total = e.diff(input_);
  for (const GiNaC::symbol& s : symbols_of(e)) {
    const auto it = derivative_of_.find(s);
    if (it != derivative_of_.end()) total += e.diff(s) * it->second;
  }
  return total.subs(trig_back_);
}

GiNaC::ex ChainDerivative::of(const GiNaC::ex& e) const { return partial_sum(e); }

}  // namespace kinsynth::symbolic
