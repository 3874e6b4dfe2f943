#include "dh_by_hand.hpp"

#include <cmath>

namespace kinsynth::testing {

Eigen::Matrix4d standard_dh_matrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct,
       st, ct * ca, -ct * sa, a * st,
       0, sa, ca, d,
       0, 0, 0, 1;
  return A;
}

Eigen::Matrix4d modified_dh_matrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st, 0, a,
       st * ca, ct * ca, -sa, -sa * d,
       st * sa, ct * sa, ca, ca * d,
       0, 0, 0, 1;
  return A;
}

namespace {

template <class LinkMatrix>
Eigen::Matrix4d chain(const std::vector<DhLink>& links, const Eigen::VectorXd& q, LinkMatrix link_matrix) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const DhLink& l = links[i];
    const double qi = q[static_cast<Eigen::Index>(i)];
    T = T * link_matrix(l.a, l.alpha, l.revolute ? l.d : l.d + qi, l.revolute ? l.theta + qi : l.theta);
  }
  return T;
}

}  // namespace

Eigen::Matrix4d standard_dh_chain(const std::vector<DhLink>& links, const Eigen::VectorXd& q) {
  return chain(links, q, standard_dh_matrix);
}

Eigen::Matrix4d modified_dh_chain(const std::vector<DhLink>& links, const Eigen::VectorXd& q) {
  return chain(links, q, modified_dh_matrix);
}

}  // namespace kinsynth::testing
