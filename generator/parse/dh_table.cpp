#include "parse/dh_table.hpp"

namespace kinsynth {
namespace {

constexpr Elementary kTx{Motion::Translation, Axis::X};
constexpr Elementary kTz{Motion::Translation, Axis::Z};
constexpr Elementary kRx{Motion::Rotation, Axis::X};
constexpr Elementary kRz{Motion::Rotation, Axis::Z};

void append_joint(ModelBuilder& b, const DhRow& row) {
  if (row.type == JointType::Revolute)
    b.add_joint(kRz, row.variable, row.theta);
  else
    b.add_joint(kTz, row.variable, row.d);
}

}  // namespace

void append_dh_table(ModelBuilder& b, DhConvention convention, const std::vector<DhRow>& rows,
                     int first_block) {
  int block = first_block;  // the block between the previous joint and the next
  for (const DhRow& row : rows) {
    if (convention == DhConvention::Standard) {
      if (row.type == JointType::Prismatic) b.add_parameter(kRz, block, row.theta);
      append_joint(b, row);
      ++block;
      if (row.type == JointType::Revolute) b.add_parameter(kTz, block, row.d);
      b.add_parameter(kTx, block, row.a);
      b.add_parameter(kRx, block, row.alpha);
    } else {
      b.add_parameter(kTx, block, row.a);
      b.add_parameter(kRx, block, row.alpha);
      if (row.type == JointType::Prismatic) b.add_parameter(kRz, block, row.theta);
      append_joint(b, row);
      ++block;
      if (row.type == JointType::Revolute) b.add_parameter(kTz, block, row.d);
    }
  }
}

}  // namespace kinsynth
