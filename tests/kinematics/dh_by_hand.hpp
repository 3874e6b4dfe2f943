// Textbook Denavit-Hartenberg link matrices written out entry by entry, a
// second method independent of the tool's factor machinery.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace kinsynth::testing {

struct DhLink {
  bool revolute = true;
  double a = 0, alpha = 0, d = 0, theta = 0;
};

// Standard DH: A = Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)
//   [ ct  -st*ca   st*sa   a*ct ]
//   [ st   ct*ca  -ct*sa   a*st ]
//   [ 0    sa      ca      d    ]
Eigen::Matrix4d standard_dh_matrix(double a, double alpha, double d, double theta);

// Modified DH (Craig): A = Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d)
//   [ ct      -st      0     a      ]
//   [ st*ca    ct*ca  -sa   -sa*d   ]
//   [ st*sa    ct*sa   ca    ca*d   ]
Eigen::Matrix4d modified_dh_matrix(double a, double alpha, double d, double theta);

// Product of the link matrices with the joint variable added to theta
// (revolute) or d (prismatic).
Eigen::Matrix4d standard_dh_chain(const std::vector<DhLink>& links, const Eigen::VectorXd& q);
Eigen::Matrix4d modified_dh_chain(const std::vector<DhLink>& links, const Eigen::VectorXd& q);

}  // namespace kinsynth::testing
