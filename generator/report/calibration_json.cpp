#include "report/calibration_json.hpp"

#include "estimation/parameter_correlation.hpp"
#include "report/json_writer.hpp"
#include "report/validation_json.hpp"

namespace kinsynth {


std::string calibration_json(const CalibrationResult& r, const std::string& data_file, const ResidualReport& residuals,
                             const std::vector<ValidationRecord>& validations) {
  const EstimationSummary& s = r.estimation;
  JsonWriter j;
  j.begin_object();
  j.key("data").value(data_file);
  j.key("measure").value(measurement_name(r.kind));
  j.key("measurements").value(s.solver.measurements);
  j.key("converged").value(s.converged);
  j.key("message").value(s.message);
  j.key("iterations").value(s.iterations);
  j.key("rms_before").value(s.rms_before);
  j.key("rms_after").value(s.rms_after);
  j.key("residual_sigma").value(s.residual_sigma);
  j.key("loss").begin_object();
  j.key("kind").value(runtime::loss_name(s.loss.kind));
  if (!s.loss.is_squared()) {
    j.key("scale").value(s.loss.scale);
    j.key("scale_estimated").value(r.loss_scale_estimated);
    if (r.loss_scale_estimated) j.key("robust_sigma").value(r.robust_sigma);
  }
  j.end_object();
  j.key("rank").value(s.solver.rank.rank);
  j.key("condition_number").value(s.condition_number);
  j.key("parameters").begin_array();
  for (const ParameterEstimate& p : r.parameters)
    j.object({{"name", p.name}, {"unit", p.motion == Motion::Translation ? "m" : "rad"}, {"nominal", p.nominal},
              {"estimate", p.estimate}, {"sigma", p.sigma}, {"placement", p.placement}});
  j.end_array();
  j.key("correlation");
  if (s.covariance.size() == 0) {
    j.null();
  } else {
    const Eigen::MatrixXd correlation = correlation_matrix(s.covariance);
    j.begin_array();
    for (Eigen::Index a = 0; a < correlation.rows(); ++a) {
      j.begin_array();
      for (Eigen::Index b = 0; b < correlation.cols(); ++b) j.value(correlation(a, b));
      j.end_array();
    }
    j.end_array();
    j.key("correlated_pairs").begin_array();
    for (const CorrelatedPair& p : strongest_correlations(correlation)) {
      j.begin_object();
      j.key("first").value(r.parameters[static_cast<std::size_t>(p.first)].name);
      j.key("second").value(r.parameters[static_cast<std::size_t>(p.second)].name);
      j.key("correlation").value(p.correlation);
      j.end_object();
    }
    j.end_array();
  }
  j.key("residuals").begin_object();
  j.key("sigma").value(residuals.sigma);
  j.key("outlier_k").value(residuals.outlier_k);
  j.key("rounding_level").value(residuals.rounding_level);
  j.key("outliers").begin_array();
  for (long i : residuals.outliers) j.value(residuals.pose_numbers[static_cast<std::size_t>(i)]);
  j.end_array();
  j.key("poses").begin_array();
  for (std::size_t i = 0; i < residuals.after.size(); ++i) {
    j.begin_object();
    j.key("pose").value(residuals.pose_numbers[i]);
    j.key("norm_before").value(residuals.before[i].norm);
    j.key("t_before").value(residuals.before[i].standardized_rms);
    j.key("norm_after").value(residuals.after[i].norm);
    j.key("t_after").value(residuals.after[i].standardized_rms);
    j.key("weight").value(residuals.after[i].weight);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  if (r.placement) {
    j.key("placement").begin_array();
    for (double v : *r.placement) j.value(v);
    j.end_array();
  }
  j.key("validation").begin_array();
  for (const ValidationRecord& v : validations) {
    j.begin_object();
    j.key("data").value(v.data);
    j.key("poses").value(v.calibrated.poses);
    write_validation(j, "nominal", v.nominal);
    write_validation(j, "calibrated", v.calibrated);
    const double sigma = outlier_sigma(residuals);
    j.key("likely_bad_measurements").begin_array();
    for (const std::size_t i : validation_outliers(v.calibrated, sigma, residuals.outlier_k)) {
      j.begin_object();
      j.key("pose").value(v.calibrated.pose_numbers[i]);
      j.key("standardized").value(v.calibrated.weighted_error[i] / sigma);
      j.key("position_error").value(v.calibrated.position_error[i]);
      if (v.calibrated.has_orientation) j.key("orientation_error").value(v.calibrated.orientation_error[i]);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("warnings").value(r.warnings);
  j.end_object();
  return j.str() + "\n";
}

}  // namespace kinsynth
