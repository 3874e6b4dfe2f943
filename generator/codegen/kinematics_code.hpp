// The bodies of the generated kinematics functions, built from the symbolic
// chain: what depends only on the parameters (prepared once per parameter
// vector), a single-pose evaluation written out element by element (one of
// the two a header may have; the other is frame_chain_code.hpp's) and the
// batch evaluation, each with its outputs selected at compile time by a
// mask (support::Output in the emitted code). Jacobian columns come from
// differential transforms (as in kinematics/jacobian.cpp), written on the
// frame temporaries, so they share all the work of the pose.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "codegen/cpp_printer.hpp"
#include "codegen/straight_line_code.hpp"
#include "kinematics/jacobian.hpp"
#include "model/model.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace kinsynth {

// The bits of the emitted support::Output mask.
enum OutputBit : unsigned {
  pose_output = 1u,
  joint_jacobian_output = 2u,
  measurement_output = 4u,
  identification_output = 8u,
  flange_output = 16u,
};

class KinematicsCode {
 public:
  KinematicsCode(const Model& model, Measurement measurement);

  // The members of the emitted Prepared<T> (declarations, or nothing), and
  // the statements of detail::prepare(params, sincos) that fill them.
  std::string prepared_members() const;
  EmittedCode prepare() const;
  // The names of those members: parameters by their names (Tx1), the sine
  // and cosine of a parameter angle as s_<name> and c_<name>, other
  // definitions by theirs.
  std::vector<std::string> prepared_names() const;

  // The bodies of detail::evaluate<Outputs> and detail::evaluate_batch<Outputs>.
  std::string evaluate() const;
  std::string evaluate_batch() const;

  // Operations per pose of an evaluation with the outputs `mask`.
  OperationCount cost(unsigned mask) const;
  OperationCount batch_cost(unsigned mask) const;

  // Per entry of the identification Jacobian (row-major): whether it can be
  // nonzero. False where the entry is zero whatever the pose and the
  // parameters, as a base translation's column is along the other axes.
  std::vector<bool> identification_nonzero() const;

  // The free parameters (those in the generated params array), in
  // Model::parameters order.
  const std::vector<std::size_t>& free_parameters() const { return free_; }

 private:
  struct MaskedBlock {
    unsigned mask;
    OutputBlock block;
  };
  // Output blocks writing into the named arrays, each under `array != nullptr`.
  std::vector<MaskedBlock> output_blocks() const;
  std::vector<OutputBlock> blocks_of(const std::vector<MaskedBlock>& blocks, unsigned mask) const;
  // The blocks' distinct masks in order of first use, and the blocks of one
  // mask: each mask's blocks are emitted under one `if constexpr`.
  static std::vector<unsigned> block_masks(const std::vector<MaskedBlock>& blocks);
  static std::vector<OutputBlock> blocks_with_mask(const std::vector<MaskedBlock>& blocks, unsigned mask);
  // Whether `value` changes from pose to pose: it reaches a joint.
  bool varies(const GiNaC::ex& value) const;
  // The identification Jacobian's entries, row by row.
  std::vector<std::vector<GiNaC::ex>> identification_jacobian() const;
  // Column of factor k's motion (position rows, then orientation rows).
  std::vector<GiNaC::ex> factor_column(std::size_t k) const;
  // Per-pose definitions needed by the outputs of `mask`.
  std::vector<bool> per_pose_needed(unsigned mask) const;
  // The sine and cosine definitions of joint angles.
  std::vector<const symbolic::TrigDefinition*> joint_trig(const std::vector<bool>& needed) const;
  std::string pose_definitions(unsigned mask, OperationCount& count) const;
  std::string batch_body(OperationCount* count, unsigned mask) const;

  const Model& model_;
  Measurement measurement_;
  symbolic::SymbolicChain chain_;
  symbolic::DefinitionList definitions_;       // the chain's, plus tool-minus-frame differences
  std::vector<std::vector<GiNaC::ex>> lever_;  // per factor: tool point minus the frame origin
  std::vector<std::size_t> free_;
  std::set<GiNaC::ex, GiNaC::ex_is_less> varying_;  // the joints and the definitions that reach one
  std::vector<bool> per_pose_;                      // per definition: whether it depends on a joint
  std::vector<bool> prepared_;  // per definition: a member of Prepared
  std::vector<GiNaC::symbol> prepared_parameters_;  // parameters the evaluations read directly
  CppPrinter prepare_printer_;  // params[i], prepared definitions as prep.name
  CppPrinter pose_printer_;     // q[i], parameters and prepared definitions as prep.name
  CppPrinter block_printer_;    // the same, with joint j of the batch's lanes as joint_value_j
};

}  // namespace kinsynth
