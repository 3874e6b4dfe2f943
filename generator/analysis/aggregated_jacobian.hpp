// The aggregated identification Jacobian J_a of eq. (2): identification
// Jacobians stacked over m random configurations within the joint limits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/measurement.hpp"
#include "error/error.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct SamplingOptions {
  int samples = 0;           // m; 0 chooses a default well above the column count
  std::uint64_t seed = 1;    // the same seed gives the same configurations
};

struct AggregatedJacobian {
  Eigen::MatrixXd J;                  // (m * rows) x columns
  Eigen::MatrixXd configurations;     // dof x m, the sampled q
  // Column c belongs to model parameter parameter_of_column[c], or to a
  // measuring-frame parameter (relative measurements) when it is -1.
  std::vector<int> parameter_of_column;
  std::vector<std::string> column_names;  // parameter names; "M.Tx".. for the measuring frame
  int measuring_frame_columns = 0;        // 6 for relative measurements, else 0
};

// Columns: the model's non-fixed parameters in Model::parameters order, then
// for relative measurements the six parameters of the measuring frame's
// unknown placement. Evaluated at the nominal parameter values.
// Throws InputError with a clear message on too few samples or
// joint limits that collapse the sampling.
AggregatedJacobian aggregated_jacobian(const Model& model, const MeasurementSpec& measurement,
                                       const SamplingOptions& sampling);

// The same at given configurations (dof x m, one per column): the
// identification Jacobian of a measurement plan, whatever the rig measures.
AggregatedJacobian aggregated_jacobian_at(const Model& model, const MeasurementSpec& measurement,
                                          const Eigen::MatrixXd& configurations);

// The m that aggregated_jacobian() uses: sampling.samples, or when that is 0
// the default max(200, 10 x columns).
int resolved_sample_count(const Model& model, const MeasurementSpec& measurement, const SamplingOptions& sampling);

}  // namespace kinsynth
