#include "estimation/calibration.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "error/error.hpp"
#include "estimation/point_registration.hpp"
#include "estimation/pose_inversion.hpp"
#include "estimation/robust_scale.hpp"
#include "estimation/weight_balance.hpp"
#include "kinematics/forward.hpp"
#include "model/model_error.hpp"

namespace kinsynth {

Model with_measuring_frame(const Model& robot, const BlockValues& placement) {
  Model m = robot;
  std::vector<Factor> front;
  for (int k = 0; k < 6; ++k) {
    if (m.find_parameter(placement_parameter_names[k]))
      throw ModelError(fmt::format("the model already has a parameter named {}, the name of the measuring frame's",
                                   placement_parameter_names[k]));
    Parameter p;
    p.name = placement_parameter_names[k];
    p.motion = elementary_from_index(k);
    p.block = -1;
    p.nominal = placement[static_cast<std::size_t>(k)];
    front.push_back({Factor::Kind::Parameter, p.motion, m.parameters.size(), 0.0});
    m.parameters.push_back(p);
  }
  m.factors.insert(m.factors.begin(), front.begin(), front.end());
  assign_roles(m);
  return m;
}

BlockValues placement_of(const Model& augmented, const Eigen::VectorXd& params) {
  BlockValues v{};
  for (int k = 0; k < 6; ++k)
    v[static_cast<std::size_t>(k)] = params[static_cast<Eigen::Index>(*augmented.find_parameter(placement_parameter_names[k]))];
  return v;
}

BlockValues register_measuring_frame(const Model& robot, const Observations& obs, double* rms_residual) {
  const Eigen::Index m = obs.configurations.cols();
  Eigen::Matrix3Xd nominal(3, m);
  const Eigen::VectorXd params = robot.nominal_parameters();
  for (Eigen::Index i = 0; i < m; ++i) nominal.col(i) = measured_pose(robot, obs.configurations.col(i), params).position;
  // The measurements' own weights, as the fit weighs their positions (the
  // mean over x, y, z of the squared coordinate weights: 1/sigma^2 per
  // point): a point the file trusts little pulls the start as little as it
  // pulls the fit.
  Eigen::VectorXd weights(m);
  for (Eigen::Index i = 0; i < m; ++i)
    weights[i] = coordinate_weights(obs, i, obs.measured.rows()).head<3>().squaredNorm() / 3.0;
  const PointRegistration fit = register_points(nominal, obs.measured.topRows<3>(), false, weights);
  if (rms_residual) *rms_residual = fit.rms_residual;
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = fit.rotation;
  M.translation() = fit.translation;
  return decompose_block(M);
}

namespace {

bool is_placement(const std::string& name) {
  for (const char* n : placement_parameter_names)
    if (name == n) return true;
  return false;
}

void add_warnings(CalibrationResult& r, const CalibrationOptions& o) {
  for (const ParameterEstimate& p : r.parameters) {
    const bool length = p.motion == Motion::Translation;
    const double scale = length ? 1e3 : 180.0 / std::numbers::pi;
    const char* unit = length ? "mm" : "deg";
    if (!p.placement) {
      const double change = p.motion == Motion::Rotation ? wrapped_angle(p.estimate - p.nominal) : p.estimate - p.nominal;
      const double bound = length ? o.length_bound : o.angle_bound;
      if (std::abs(change) > bound)
        r.warnings.push_back(fmt::format("{} moved {:.4g} {} from nominal, beyond the plausible {:.4g} {}: check the "
                                         "model, the data's units, or start nearer the truth",
                                         p.name, change * scale, unit, bound * scale, unit));
    }
    // A sigma at least half the value itself: the parameter is barely
    // determined (only for values clear of zero; a zero nominal carries no
    // scale to compare with).
    if (std::isfinite(p.sigma) && std::abs(p.estimate) > (length ? 1e-4 : 1e-4) && p.sigma > 0.5 * std::abs(p.estimate))
      r.warnings.push_back(fmt::format("{} = {:.6g} {} has a standard deviation of {:.4g} {}, large against its value",
                                       p.name, p.estimate * scale, unit, p.sigma * scale, unit));
  }
}

// Pose data whose weighted position and orientation residuals spread
// unlike each other: the sigmas (or their absence) misweigh the two kinds
// (weight_balance.hpp). Read at the estimate, from the residuals the fit
// saw.
void warn_on_unbalanced_weights(CalibrationResult& r, Measurement observed, const Observations& obs,
                                const CalibrationOptions& o) {
  const EstimationSummary& s = r.estimation;
  if (!s.parameters.allFinite() || r.rounding_level) return;
  const Eigen::MatrixXd residuals = measurement_residuals(r.fitted, observed, obs, s.parameters);
  const std::optional<WeightBalance> b = weight_balance(residuals, weighted_residuals(obs, residuals),
                                                        static_cast<Eigen::Index>(s.estimated.size()));
  if (!b || (b->ratio <= weight_balance_limit && b->ratio >= 1.0 / weight_balance_limit)) return;
  const bool given = obs.coordinate_scale.size() == 6;
  r.warnings.push_back(fmt::format(
      "after weighting, the orientation residuals spread {:.3g} times as much as the position residuals (per "
      "coordinate, 1.4826 MAD: position {:.3g} mm, orientation {:.3g} deg): the weights ({}) do not match the "
      "data's noise, so the fit over-trusts the {} coordinates{}; these spreads suggest --position-sigma {:.3g}mm "
      "--orientation-sigma {:.3g}deg",
      b->ratio, b->position_sigma * 1e3, b->orientation_sigma * 180.0 / std::numbers::pi,
      given ? "from --position-sigma and --orientation-sigma" : "1 m against 1 rad, as no sigmas were given",
      b->ratio > 1.0 ? "orientation" : "position",
      o.solver.loss.is_squared() ? "" : ", and the robust loss's one scale fits neither kind",
      b->position_sigma * 1e3, b->orientation_sigma * 180.0 / std::numbers::pi));
}

// A file in other units than the model shows as a scale between the
// measured and the nominal tool points: mm read as metres gives 1000 (not
// for inverted poses, whose points are the measuring frame's).
void warn_on_unit_scale(CalibrationResult& r, const Model& robot, const Observations& obs) {
  try {
    Eigen::Matrix3Xd nominal(3, obs.configurations.cols());
    const Eigen::VectorXd params = robot.nominal_parameters();
    for (Eigen::Index i = 0; i < nominal.cols(); ++i)
      nominal.col(i) = measured_pose(robot, obs.configurations.col(i), params).position;
    const double scale = register_points(nominal, obs.measured.topRows<3>(), true).scale;
    if (scale > 3.0 || scale < 1.0 / 3.0)
      r.warnings.push_back(fmt::format(
          "the measured points spread {:.4g} times as far as the model's: the measurement file's units may be wrong "
          "(values without a unit are metres and radians unless the file declares '# units: mm deg' or --units "
          "says so)",
          scale));
  } catch (const InputError&) {
    // Too few or non-finite points: the estimation below says what is wrong.
  }
}

// Poses of the measuring frame in the end frame (a camera on the flange
// reporting the target it sees) read as the rig's convention register far
// worse than their inverses: 916 mm against 5 mm for the PUMA-560 with a
// camera 0.7 m from its target. Ten times better inverted, and worse than
// 1 mm as read, is no accident of a few bad poses. True when it warned.
bool warn_on_inverted_poses(CalibrationResult& r, MeasurementKind kind, const Model& robot, const Observations& obs) {
  if (kind != MeasurementKind::RelativePose || !(r.registration_rms > 1e-3)) return false;
  try {
    Observations inverted = obs;
    invert_poses(inverted);
    double inverted_rms = 0;
    register_measuring_frame(robot, inverted, &inverted_rms);
    if (!(10 * inverted_rms < r.registration_rms)) return false;
    r.warnings.push_back(fmt::format(
        "the poses register with the model far better inverted (RMS {:.4g} mm against {:.4g} mm as read): if the "
        "rig reports the measuring frame in the end frame (a camera on the flange seeing a fixed target), read the "
        "file with --inverse-poses",
        inverted_rms * 1e3, r.registration_rms * 1e3));
    return true;
  } catch (const InputError&) {
    return false;  // the inverses do not register either; the fit below reports
  }
}

}  // namespace

CalibrationResult calibrate(const Model& robot, MeasurementKind kind, const Observations& obs,
                            const CalibrationOptions& options) {
  CalibrationResult r;
  r.kind = kind;
  const Measurement observed = observed_quantity(kind);
  r.fitted = robot;
  bool inverted = false;
  if (is_relative(kind)) {
    r.placement_start = register_measuring_frame(robot, obs, &r.registration_rms);
    r.fitted = with_measuring_frame(robot, *r.placement_start);
    inverted = warn_on_inverted_poses(r, kind, robot, obs);
  }
  if (!inverted) warn_on_unit_scale(r, robot, obs);
  // Degrees read as radians show as revolute joints beyond a turn.
  for (std::size_t j = 0; j < robot.dof() && static_cast<Eigen::Index>(j) < obs.configurations.rows(); ++j) {
    if (robot.joints[j].type != JointType::Revolute || obs.configurations.cols() == 0) continue;
    const double largest = obs.configurations.row(static_cast<Eigen::Index>(j)).cwiseAbs().maxCoeff();
    if (largest > 2.0 * std::numbers::pi + 1e-9) {
      r.warnings.push_back(fmt::format("joint {} reaches {:.4g} rad, more than a turn: were degrees read as radians? "
                                       "(declare '# units: deg' in the file or give --units deg)",
                                       robot.joints[j].variable, largest));
      break;
    }
  }
  runtime::IdentificationOptions plain = options.solver;
  plain.loss = runtime::RobustLoss{};
  r.estimation = estimate_parameters(r.fitted, observed, obs, plain);
  // Noise-free data: the plain fit leaves rounding, which a robust loss
  // would scale itself to and then "discount"; the plain estimate stands.
  r.rounding_level = r.estimation.parameters.allFinite() && at_rounding_level(r.estimation.rms_after, obs);
  if (!options.solver.loss.is_squared() && r.rounding_level)
    r.warnings.push_back(fmt::format("the residuals are at rounding level (RMS {:.3g}): noise-free data, so the {} "
                                     "loss has nothing to discount and the plain least-squares estimate is kept",
                                     r.estimation.rms_after, runtime::loss_name(options.solver.loss.kind)));
  if (!options.solver.loss.is_squared() && r.estimation.parameters.allFinite() && !r.rounding_level) {
    // Reweighting needs residuals that reflect the noise, not the nominal
    // model's geometric errors: start from the plain estimate.
    runtime::IdentificationOptions robust = options.solver;
    r.plain = r.estimation;
    if (options.loss_scale) {
      robust.loss.scale = *options.loss_scale;
      r.estimation = estimate_parameters(r.fitted, observed, obs, robust, &r.plain->parameters);
    } else {
      // The plain fit spreads an outlier over the other residuals, which
      // overstates the noise; the scale is re-estimated from each robust
      // fit until it settles (within 1 %, at most five rounds).
      r.loss_scale_estimated = true;
      RobustScale scale = robust_scale(weighted_residuals(r.fitted, observed, obs, r.plain->parameters));
      for (int round = 0; round < 5; ++round) {
        robust.loss.scale = scale.scale;
        r.robust_sigma = scale.sigma;
        const Eigen::VectorXd start = r.estimation.parameters;
        r.estimation = estimate_parameters(r.fitted, observed, obs, robust, &start);
        if (!r.estimation.parameters.allFinite()) break;
        scale = robust_scale(weighted_residuals(r.fitted, observed, obs, r.estimation.parameters));
        if (std::abs(scale.scale - robust.loss.scale) <= 0.01 * robust.loss.scale) break;
      }
    }
    r.estimation.rms_before = r.plain->rms_before;
    // The weighted squares sum w_i r_i^T r_i grow with a discounted
    // outlier (a |r| for Huber); the noise is the robust scale of the
    // residuals at the estimate instead, and cov = sigma^2 (J^T W J)^-1
    // keeps the final weights.
    const EstimationSummary& e = r.estimation;
    if (e.parameters.allFinite() && e.residual_sigma > 0) {
      const double sigma = robust_scale(weighted_residuals(r.fitted, observed, obs, e.parameters)).sigma;
      r.estimation.covariance *= (sigma / e.residual_sigma) * (sigma / e.residual_sigma);
      r.estimation.residual_sigma = sigma;
      r.estimation.solver.residual_sigma = sigma;
      r.estimation.message = r.estimation.solver.message();
    }
  }
  const EstimationSummary& s = r.estimation;
  r.calibrated = robot;
  for (std::size_t i = 0; i < robot.parameters.size(); ++i)
    r.calibrated.parameters[i].nominal = s.parameters[static_cast<Eigen::Index>(i)];
  if (is_relative(kind)) r.placement = placement_of(r.fitted, s.parameters);
  for (std::size_t c = 0; c < s.estimated.size(); ++c) {
    const Parameter& p = r.fitted.parameters[s.estimated[c]];
    ParameterEstimate e;
    e.name = p.name;
    e.motion = p.motion.motion;
    e.nominal = p.nominal;
    e.estimate = s.parameters[static_cast<Eigen::Index>(s.estimated[c])];
    const auto i = static_cast<Eigen::Index>(c);
    e.sigma = s.covariance.size() > 0 ? std::sqrt(s.covariance(i, i)) : NAN;
    e.placement = is_placement(p.name);
    r.parameters.push_back(e);
  }
  add_warnings(r, options);
  warn_on_unbalanced_weights(r, observed, obs, options);
  return r;
}

}  // namespace kinsynth
