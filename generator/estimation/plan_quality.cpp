#include "estimation/plan_quality.hpp"

#include <cmath>
#include <limits>

#include "estimation/pose_selection.hpp"

namespace kinsynth {

std::vector<bool> length_columns(const Model& model, const AggregatedJacobian& a) {
  std::vector<bool> out;
  for (std::size_t c = 0; c < a.column_names.size(); ++c) {
    const int p = a.parameter_of_column[c];
    // Measuring-frame columns are named M.Tx .. M.Rz.
    out.push_back(p >= 0 ? model.parameters[static_cast<std::size_t>(p)].motion.motion == Motion::Translation
                         : a.column_names[c].size() > 2 && a.column_names[c][2] == 'T');
  }
  return out;
}

PlanQuality assess_plan(const Model& model, const MeasurementSpec& measurement, const Eigen::MatrixXd& configurations,
                        DesignCriterion criterion, const Eigen::VectorXd& column_scale, double sigma) {
  const AggregatedJacobian a = aggregated_jacobian_at(model, measurement, configurations);
  PlanQuality q;
  q.configurations = configurations.cols();
  q.column_names = a.column_names;
  q.column_is_length = length_columns(model, a);
  q.rank = decide_rank(a.J);
  const Eigen::Index p = a.J.cols();
  q.identifiable = q.rank.rank == p && q.rank.zero_columns.empty();
  q.criterion = plan_criterion(criterion, a.J, column_scale);
  if (!q.identifiable) {
    q.condition = std::numeric_limits<double>::infinity();
    return q;
  }
  q.condition = q.rank.singular_values[0] / q.rank.singular_values[p - 1];
  // With J S = U Sigma V^T (S the unit-norm scaling), (J^T J)^-1 =
  // S V Sigma^-2 V^T S: its diagonal from the SVD, without forming J^T J,
  // whose condition is the square of J's.
  q.sigma.resize(p);
  for (Eigen::Index c = 0; c < p; ++c) {
    double v = 0;
    for (Eigen::Index k = 0; k < p; ++k)
      v += q.rank.V(c, k) * q.rank.V(c, k) / (q.rank.singular_values[k] * q.rank.singular_values[k]);
    q.sigma[c] = sigma * q.rank.column_scale[c] * std::sqrt(v);
  }
  return q;
}

}  // namespace kinsynth
