#include "estimation/point_registration.hpp"

#include <string>

namespace kinsynth {

PointRegistration register_points(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& g, bool fit_scale,
                                  const Eigen::VectorXd& weights) {
  const Eigen::Index m = p.cols();
  if (g.cols() != m)
    throw InputError("point registration: " + std::to_string(g.cols()) + " points for " + std::to_string(m) +
                     " images");
  if (weights.size() != 0 && weights.size() != m)
    throw InputError("point registration: " + std::to_string(weights.size()) + " weights for " + std::to_string(m) +
                     " points");
  const PointRegistration fit = runtime::register_points(p, g, fit_scale, weights.size() ? weights.data() : nullptr);
  if (fit.problem) throw InputError(std::string("point registration: ") + fit.problem);
  return fit;
}

}  // namespace kinsynth
