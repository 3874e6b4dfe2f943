#include "analysis/aggregated_jacobian.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/joint_sampling.hpp"
#include "error/error.hpp"
#include "kinematics/forward.hpp"

namespace kinsynth {
namespace {

constexpr const char* kMeasuringFrameNames[6] = {"M.Tx", "M.Ty", "M.Tz", "M.Rx", "M.Ry", "M.Rz"};

// The default m: ten configurations per column and never fewer than 200, so
// that m is well above the parameter count as the paper asks.
int default_samples(Eigen::Index columns) { return std::max<int>(200, 10 * static_cast<int>(columns)); }

// Columns of the measuring frame's placement M at M = identity: those of a
// block [Tx Ty Tz Rx Ry Rz] in front of the base. A translation moves the
// observed point along a base axis, a rotation turns it about that axis
// through the base origin.
void measuring_frame_columns(const Eigen::Vector3d& tool, Measurement m, Eigen::Ref<Eigen::MatrixXd> out) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k);
    out.col(k).head<3>() = axis;
    out.col(3 + k).head<3>() = axis.cross(tool);
    if (m == Measurement::Pose) {
      out.col(k).tail<3>().setZero();
      out.col(3 + k).tail<3>() = axis;
    }
  }
}

}  // namespace

int resolved_sample_count(const Model& model, const MeasurementSpec& measurement, const SamplingOptions& sampling) {
  const Eigen::Index columns = static_cast<Eigen::Index>(model.free_parameters().size()) +
                               (is_relative(measurement.kind) ? 6 : 0);
  return sampling.samples > 0 ? sampling.samples : default_samples(columns);
}

AggregatedJacobian aggregated_jacobian(const Model& nominal, const MeasurementSpec& measurement,
                                       const SamplingOptions& sampling) {
  const Eigen::Index columns = static_cast<Eigen::Index>(nominal.free_parameters().size()) +
                               (is_relative(measurement.kind) ? 6 : 0);
  if (sampling.samples < 0) throw InputError(fmt::format("sample count {} is negative", sampling.samples));
  const int m = resolved_sample_count(nominal, measurement, sampling);
  if (m < columns)
    throw InputError(fmt::format(
        "too few samples: m = {} configurations for {} unknown columns; at least {} are needed "
        "(the paper asks for m well above the parameter count)",
        m, columns, columns));
  return aggregated_jacobian_at(nominal, measurement, sample_configurations(nominal, m, sampling.seed));
}

AggregatedJacobian aggregated_jacobian_at(const Model& nominal, const MeasurementSpec& measurement,
                                          const Eigen::MatrixXd& configurations) {
  Model model = nominal;
  if (measurement.tool_point) model.tool_point = *measurement.tool_point;
  const Measurement observed = observed_quantity(measurement.kind);
  const Eigen::Index rows = measurement_rows(observed);
  const std::vector<std::size_t> free = model.free_parameters();
  const int frame_columns = is_relative(measurement.kind) ? 6 : 0;
  const Eigen::Index columns = static_cast<Eigen::Index>(free.size()) + frame_columns;
  if (configurations.rows() != static_cast<Eigen::Index>(model.dof()))
    throw InputError(fmt::format("configurations have {} joint values each, the model has {} joints",
                                            configurations.rows(), model.dof()));
  const Eigen::Index m = configurations.cols();

  AggregatedJacobian a;
  a.configurations = configurations;
  a.measuring_frame_columns = frame_columns;
  for (std::size_t p : free) {
    a.parameter_of_column.push_back(static_cast<int>(p));
    a.column_names.push_back(model.parameters[p].name);
  }
  for (int k = 0; k < frame_columns; ++k) {
    a.parameter_of_column.push_back(-1);
    a.column_names.emplace_back(kMeasuringFrameNames[k]);
  }

  a.J.resize(rows * m, columns);
  const Eigen::VectorXd params = model.nominal_parameters();
  const Eigen::Vector3d tool_in_end = model.tool_point_or_origin();
  // Reused for every sample, so that filling J does not allocate per sample.
  KinematicsWorkspace ws;
  Eigen::MatrixXd all_params(rows, static_cast<Eigen::Index>(model.parameter_count()));
  for (Eigen::Index s = 0; s < m; ++s) {
    identification_jacobian(model, a.configurations.col(s), params, observed, all_params, ws);
    auto block = a.J.middleRows(s * rows, rows);
    for (std::size_t c = 0; c < free.size(); ++c)
      block.col(static_cast<Eigen::Index>(c)) = all_params.col(static_cast<Eigen::Index>(free[c]));
    if (frame_columns > 0) {
      const Eigen::Isometry3d end = ws.frames.empty() ? Eigen::Isometry3d::Identity() : ws.frames.back();
      measuring_frame_columns(end * tool_in_end, observed,
                              block.rightCols(frame_columns));
    }
  }
  return a;
}

}  // namespace kinsynth
