#include "codegen/choose_evaluation.hpp"

namespace kinsynth {
namespace {

double operations(const std::vector<OperationCount>& counts) {
  double total = 0;
  for (const OperationCount& c : counts) total += c.multiplications + c.additions;
  return total;
}

}  // namespace

SinglePoseForm choose_single_pose_form(const std::vector<OperationCount>& element_by_element,
                                       const std::vector<OperationCount>& frame_by_frame) {
  return operations(frame_by_frame) <= frame_recurrence_operation_allowance * operations(element_by_element)
             ? SinglePoseForm::FrameByFrame
             : SinglePoseForm::ElementByElement;
}

}  // namespace kinsynth
