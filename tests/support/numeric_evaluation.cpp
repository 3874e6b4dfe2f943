#include "support/numeric_evaluation.hpp"

#include <sstream>
#include <stdexcept>

namespace kinsynth::symbolic {

NumericValues::NumericValues(const SymbolicChain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& params) {
  for (std::size_t i = 0; i < chain.joints.size(); ++i)
    values_[chain.joints[i]] = GiNaC::numeric(q[static_cast<Eigen::Index>(i)]);
  for (std::size_t i = 0; i < chain.parameters.size(); ++i)
    if (chain.parameters[i]) values_[*chain.parameters[i]] = GiNaC::numeric(params[static_cast<Eigen::Index>(i)]);
  add(chain.definitions);
}

void NumericValues::add(const DefinitionList& definitions) {
  for (const Definition& d : definitions.definitions()) values_[d.symbol] = GiNaC::numeric((*this)(d.value));
}

double NumericValues::operator()(const GiNaC::ex& e) const {
  const GiNaC::ex v = GiNaC::evalf(e.subs(values_));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    std::ostringstream text;
    text << "expression without a numeric value: " << e;
    throw std::invalid_argument(text.str());
  }
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Eigen::Isometry3d evaluate_end_frame(const SymbolicChain& chain, const NumericValues& values) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 4; ++j) t.matrix()(i, j) = values(chain.end_frame(i, j));
  return t;
}

Eigen::Vector3d evaluate_tool_position(const SymbolicChain& chain, const NumericValues& values) {
  return {values(chain.tool_position(0, 0)), values(chain.tool_position(1, 0)), values(chain.tool_position(2, 0))};
}

}  // namespace kinsynth::symbolic
