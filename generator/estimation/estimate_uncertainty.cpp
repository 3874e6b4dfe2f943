#include "estimation/estimate_uncertainty.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "error/error.hpp"

namespace kinsynth {

Model calibrated_model(const Model& model, const EstimationSummary& estimate) {
  Model calibrated = model;
  for (std::size_t i = 0; i < calibrated.parameters.size(); ++i)
    calibrated.parameters[i].nominal = estimate.parameters[static_cast<Eigen::Index>(i)];
  return calibrated;
}

EstimateUncertainty estimate_uncertainty(const Model& model, Measurement m, const Observations& observations,
                                         const EstimationSummary& estimate) {
  const auto rows = observations.measured.size();
  const auto estimated = estimate.estimated.size();
  if (rows <= static_cast<Eigen::Index>(estimated))
    throw InputError(std::to_string(rows) + " measured values cannot determine " + std::to_string(estimated) +
                     " parameters");
  EstimateUncertainty out;
  out.sigma = std::sqrt(estimate.final_cost / static_cast<double>(rows - static_cast<Eigen::Index>(estimated)));
  out.covariance = parameter_covariance(calibrated_model(model, estimate), m, observations.configurations, out.sigma);
  return out;
}

}  // namespace kinsynth
