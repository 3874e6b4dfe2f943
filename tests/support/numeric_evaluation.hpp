// Numeric values of a symbolic chain, for checking it against the numeric
// kinematics (a test reference).
#pragma once

#include <Eigen/Geometry>
#include <ginac/ginac.h>

#include "symbolic/symbolic_chain.hpp"

namespace kinsynth::symbolic {

// Every input symbol and every definition of `definitions` mapped to its
// value at joint values `q` and parameter values `params` (Model::parameters
// order; the values of folded parameters are ignored, their nominal numbers
// are already in the expressions).
class NumericValues {
 public:
  NumericValues(const SymbolicChain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& params);
  // Evaluates the definitions of a further list (e.g. derivative
  // temporaries) whose values refer to symbols known here.
  void add(const DefinitionList& definitions);
  // `e` as a double; throws std::invalid_argument naming `e` when it still
  // holds a symbol without a value.
  double operator()(const GiNaC::ex& e) const;

 private:
  GiNaC::exmap values_;
};

// The end frame and the tool point in the base frame, evaluated.
Eigen::Isometry3d evaluate_end_frame(const SymbolicChain& chain, const NumericValues& values);
Eigen::Vector3d evaluate_tool_position(const SymbolicChain& chain, const NumericValues& values);

}  // namespace kinsynth::symbolic
