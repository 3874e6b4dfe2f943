// Denavit-Hartenberg tables, standard and modified (Craig/Khalil), as an
// input form converted into the paper's notation.
//
// A row gives, for joint i: its variable, R or P, then a, alpha, d, theta.
// Standard DH: link i is Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), so
//   revolute:  Rz(q_i) [Tz Tx Rx]_i            dq_i = theta_i
//   prismatic: Rz_{i-1} Tz(q_i) [Tx Rx]_i       dq_i = d_i, Rz_{i-1} = theta_i
// Modified DH: link i is Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i), with
// the row's a and alpha belonging to the previous block:
//   revolute:  [Tx Rx]_{i-1} Rz(q_i) [Tz]_i     dq_i = theta_i
//   prismatic: [Tx Rx Rz]_{i-1} Tz(q_i)         dq_i = d_i, Rz_{i-1} = theta_i
// Factors that commute (Tz with Tx, Rx with Tx, Rz with Tz) are reordered so
// that each block reads in the paper's order.
#pragma once

#include <string>
#include <vector>

#include "model/model_builder.hpp"

namespace kinsynth {

enum class DhConvention { Standard, Modified };

struct DhRow {
  std::string variable;
  JointType type = JointType::Revolute;
  double a = 0, alpha = 0, d = 0, theta = 0;
};

// Appends the table's factors to `builder`. `first_block` is the index of
// the block before the table's first joint (0 for a table that starts at the
// base). Throws ModelError on a duplicate name.
void append_dh_table(ModelBuilder& builder, DhConvention convention, const std::vector<DhRow>& rows,
                     int first_block = 0);

}  // namespace kinsynth
