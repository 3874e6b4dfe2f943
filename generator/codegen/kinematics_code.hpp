// The bodies of the generated kinematics functions, built from the symbolic
// chain: the end pose, the joint Jacobian and the measurement with its
// identification Jacobian. Jacobian columns come from differential
// transforms (as in kinematics/jacobian.cpp), written on the frame
// temporaries, so they share all the work of the pose.
#pragma once

#include <string>
#include <vector>

#include "codegen/cpp_printer.hpp"
#include "codegen/straight_line_code.hpp"
#include "kinematics/jacobian.hpp"
#include "model/model.hpp"
#include "symbolic/symbolic_chain.hpp"

namespace kinsynth {

class KinematicsCode {
 public:
  KinematicsCode(const Model& model, Measurement measurement);

  // forward_kinematics(q, params, rotation, position)
  EmittedCode forward_kinematics() const;
  // joint_jacobian(q, params, J_pose_q): 6 x dof, row-major.
  EmittedCode joint_jacobian() const;
  // pose_and_joint_jacobian(q, params, rotation, position, J_pose_q): both
  // of the above sharing one evaluation of the frames.
  EmittedCode pose_and_joint_jacobian() const;
  // measure(q, params, g, J_g_params). `count` is that of the full path,
  // `g_only_count` that of the path without the Jacobian.
  struct MeasureCode {
    std::string text;
    OperationCount count;
    OperationCount g_only_count;
  };
  MeasureCode measure() const;

  // Batch entry points: `count` poses per call, the parameters shared. The
  // per-pose code is the same; what depends only on the parameters runs
  // once per call, and the rest runs in loops over blocks of 8 poses that
  // the compiler can vectorise, with the joint angles' sines and cosines
  // from a polynomial (detail::sincos).
  EmittedCode forward_kinematics_batch() const;
  EmittedCode joint_jacobian_batch() const;
  EmittedCode pose_and_joint_jacobian_batch() const;
  EmittedCode measure_batch() const;

  // The free parameters (those in the generated params array), in
  // Model::parameters order.
  const std::vector<std::size_t>& free_parameters() const { return free_; }

 private:
  // Output blocks writing into the named arrays.
  std::vector<OutputBlock> pose_blocks(const std::string& rotation, const std::string& position) const;
  std::vector<OutputBlock> joint_jacobian_blocks(const std::string& J) const;
  std::vector<OutputBlock> measurement_blocks(const std::string& g) const;
  std::vector<OutputBlock> identification_blocks(const std::string& J, const std::string& condition) const;
  EmittedCode batch(const std::vector<OutputBlock>& blocks, const std::vector<std::string>& pointer_lines) const;
  // Column of factor k's motion (position rows, then orientation rows).
  std::vector<GiNaC::ex> factor_column(std::size_t k) const;
  std::string finish(const std::string& body) const;

  const Model& model_;
  Measurement measurement_;
  symbolic::SymbolicChain chain_;
  symbolic::DefinitionList definitions_;        // the chain's, plus tool-minus-frame differences
  std::vector<std::vector<GiNaC::ex>> lever_;   // per factor: tool point minus the frame origin
  std::vector<std::size_t> free_;
  CppPrinter printer_;
};

}  // namespace kinsynth
