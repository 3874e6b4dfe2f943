// The same identifications solved by Ceres, as a Ceres user would set them
// up: one residual block per measurement, the parameters in one block,
// dense normal equations (the runtime's linear algebra too), one thread.
// Two cost functions: automatic differentiation (ceres::Jet) through the
// generated templated measurement, and the generated analytic Jacobian with
// its parameter-only work prepared once per evaluation point.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

namespace kinsynth::bench {

struct CeresOutcome {
  Eigen::VectorXd estimate;
  int iterations = 0;
  bool converged = false;
  std::string report;  // Ceres' one-line summary
};

bool ceres_available();
// nullopt without Ceres.
std::optional<CeresOutcome> ceres_puma_autodiff();
std::optional<CeresOutcome> ceres_puma_generated_jacobian();
std::optional<CeresOutcome> ceres_ur5_relative_autodiff();

}  // namespace kinsynth::bench
