#include "estimation/robust_scale.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "error/error.hpp"

namespace kinsynth {

namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

}  // namespace

double chi_square_quantile(int d, double z) {
  const double c = 2.0 / (9.0 * d);
  return d * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

RobustScale robust_scale(const Eigen::MatrixXd& residuals) {
  if (residuals.size() == 0) throw InputError("no residuals to estimate the loss scale from");
  std::vector<double> values(residuals.data(), residuals.data() + residuals.size());
  const double centre = median(values);
  for (double& v : values) v = std::abs(v - centre);
  RobustScale s;
  s.sigma = 1.482602218505602 * median(values);
  if (!(s.sigma > 0) || !std::isfinite(s.sigma))
    throw InputError("the residuals have no spread to estimate the loss scale from; give --loss-scale");
  // z = Phi^-1(0.95).
  s.scale = s.sigma * std::sqrt(chi_square_quantile(static_cast<int>(residuals.rows()), 1.6448536269514722));
  return s;
}

}  // namespace kinsynth
