// Which single-pose evaluation a generated header gets: element by element
// (KinematicsCode: the symbolic chain's temporaries, products by the zeros
// and ones of numeric geometry left out) or frame by frame
// (FrameChainCode: the recurrence on vector columns, all three rows of a
// frame at once).
#pragma once

#include <vector>

#include "codegen/cpp_printer.hpp"

namespace kinsynth {

enum class SinglePoseForm { ElementByElement, FrameByFrame };

// Per counted operation the frame recurrence takes about 0.8-0.9 of the
// time of element-by-element code: measured by default (SSE2: two rows in
// one vector, the third scalar), in one run, for the PUMA-560's prepared
// FK + joint Jacobian: 0.80 for the DH chain with free twists (349
// operations in 72 ns against 315 in 81 ns), 0.88 for the nominal geometry
// (205 in 63 ns against 163 in 57 ns). So it is the faster where it
// performs at most about this many times the operations of the other.
inline constexpr double frame_recurrence_operation_allowance = 1.2;

// The form for one header, from the operations (multiplications and
// additions) each form performs for the same evaluations.
SinglePoseForm choose_single_pose_form(const std::vector<OperationCount>& element_by_element,
                                       const std::vector<OperationCount>& frame_by_frame);

}  // namespace kinsynth
