#include "estimation/weight_balance.hpp"

#include "error/error.hpp"
#include "estimation/robust_scale.hpp"

namespace kinsynth {

std::optional<WeightBalance> weight_balance(const Eigen::MatrixXd& residuals, const Eigen::MatrixXd& weighted,
                                            Eigen::Index parameters) {
  const Eigen::Index m = residuals.cols();
  if (residuals.rows() != 6 || weighted.rows() != 6 || weighted.cols() != m || 6 * m - parameters < 3 * m)
    return std::nullopt;
  try {
    WeightBalance b;
    b.position_sigma = robust_scale(residuals.topRows<3>()).sigma;
    b.orientation_sigma = robust_scale(residuals.bottomRows<3>()).sigma;
    b.ratio = robust_scale(weighted.bottomRows<3>()).sigma / robust_scale(weighted.topRows<3>()).sigma;
    return b;
  } catch (const InputError&) {
    // No spread in one kind (noise-free data): nothing to compare.
    return std::nullopt;
  }
}

}  // namespace kinsynth
