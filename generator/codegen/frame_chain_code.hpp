// The single-pose evaluation of a generated header (forward_kinematics,
// flange_pose, joint_jacobian, pose_and_joint_jacobian, measure) as the
// frame recurrence of support_frame.hpp: one support call per elementary
// factor from the first joint on, on frames whose columns are vectors, and
// the Jacobian columns from the axes and origins the recurrence passes.
// The factors before the first joint depend on the parameters alone:
// prepare() composes them into one frame.
//
// It does the arithmetic of all three rows of a frame, where the
// element-by-element evaluation of KinematicsCode leaves out products by
// the zeros and ones of numeric geometry; generate_code() takes whichever
// is faster for the model (choose_evaluation.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "codegen/straight_line_code.hpp"
#include "kinematics/jacobian.hpp"
#include "model/model.hpp"

namespace kinsynth {

class FrameChainCode {
 public:
  // `prepared`: the members Prepared<T> already has (KinematicsCode's
  // prepared_names()), which the recurrence reads rather than keeping
  // copies of its own.
  FrameChainCode(const Model& model, Measurement measurement, const std::vector<std::string>& prepared);

  // Members of Prepared<T> (declaration lines, or nothing), and the
  // statements of prepare(params, sincos) that fill them.
  std::string prepared_members() const;
  EmittedCode prepare() const;

  // The body of detail::evaluate<Outputs, T>(q, prep, rotation, position,
  // flange, J_pose_q, g, J_g_params), and its operations per pose for the
  // outputs `mask` (the OutputBit values of kinematics_code.hpp).
  std::string evaluate() const;
  OperationCount cost(unsigned mask) const;

 private:
  // Where a factor's value comes from.
  struct Value {
    bool numeric = true;
    double number = 0.0;  // numeric: the value (a fixed parameter's nominal one, or a constant)
    int column = -1;      // free parameter: its column of params (and of J_g_params)
  };
  struct Step {
    const Factor* factor = nullptr;
    Value value;                  // the factor's value (a joint's: its offset)
    std::string prepared_value;   // "prep.Tx1" or "prep.frame_constants[3]" where prepare keeps it
    std::string prepared_cosine;  // the same for a free rotation's cosine and sine
    std::string prepared_sine;
    bool own_constants = false;   // in Prepared::frame_constants, which prepare() fills
    // Before the first joint and free: where Prepared::base_motions holds its
    // axis (and a rotation's origin).
    int base_motion = -1;
  };

  bool is_rotation(const Step& s) const { return s.factor->motion.motion == Motion::Rotation; }
  // Where Prepared::base_motions holds a base factor's axis (offset 0) or origin (3).
  static std::string base_motion_slot(const Step& s, int offset);
  std::string name_of(const Step& s) const;  // the free parameter's name
  std::string body(unsigned mask, OperationCount& count) const;

  const Model& model_;
  Measurement measurement_;
  std::vector<std::size_t> free_;
  std::vector<Step> base_;   // factors before the first joint, composed by prepare()
  std::vector<Step> chain_;  // the first joint and the factors after it
  int constant_count_ = 0;   // of Prepared::frame_constants
  int base_motion_size_ = 0;
};

}  // namespace kinsynth
