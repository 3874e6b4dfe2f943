// The kinematics of a Model as GiNaC expressions: the frame after every
// factor, in the joint symbols and the parameter symbols.
//
// Built factor by factor: every frame entry that is not trivial is bound to
// a temporary in `definitions`, so a 6-DOF arm with ~50 error parameters
// stays small (hundreds of short expressions) instead of one product
// expanded into a huge expression. The sine and cosine of each angle are
// bound once, as c_<name> and s_<name>.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/model.hpp"
#include "symbolic/definition_list.hpp"

namespace kinsynth::symbolic {

struct SymbolicOptions {
  // A cosine or sine of a numeric angle within this of 0 or +-1 is taken as
  // exactly that (cos(pi/2) is 6e-17 in double), so that products by it
  // vanish; the change is far below the model's own precision.
  double snap_tolerance = 1e-15;
};

// The cosine and sine of a numeric angle, each snapped to 0 or +-1 within
// the tolerance, as the chain's rotation factors take them.
struct NumericCosSin {
  double cosine;
  double sine;
};
NumericCosSin numeric_cos_sin(double angle, const SymbolicOptions& options = {});

// The cosine and sine bound for one rotation factor with a symbolic angle.
struct TrigDefinition {
  GiNaC::symbol cosine;
  GiNaC::symbol sine;
  GiNaC::ex angle;
  std::size_t factor = 0;
};

struct SymbolicChain {
  std::vector<GiNaC::symbol> joints;                     // Model::joints order
  // Model::parameters order; empty for a fixed parameter (the paper's degree
  // mark), which enters as its nominal number, as constants do.
  std::vector<std::optional<GiNaC::symbol>> parameters;
  DefinitionList definitions;                            // in evaluation order
  std::vector<TrigDefinition> trig;
  // frames[k]: 4x4 transform after factors 0..k, in the symbols above.
  std::vector<GiNaC::matrix> frames;
  GiNaC::matrix end_frame;      // 4x4; the identity for a model without factors
  GiNaC::matrix tool_position;  // 3x1 in the base frame
  std::vector<std::string> factor_labels;  // factor_label(): "Rz(q1)", "Tx2", "Tz1(fixed)"
};

SymbolicChain build_symbolic_chain(const Model& model, const SymbolicOptions& options = {});

// The exact value a factor contributes (joint symbol plus offset, parameter
// symbol, or number): the symbolic counterpart of kinsynth::factor_value().
GiNaC::ex symbolic_factor_value(const Model& model, const SymbolicChain& chain, const Factor& f);

}  // namespace kinsynth::symbolic
