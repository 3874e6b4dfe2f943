// A calibration run: the robot's parameters (and, for a relative rig, the
// measuring frame's placement) estimated from measurements, with what a
// user needs to judge the result (standard deviations, warnings).
//
// Relative rigs (paper 5.5): the measuring system stands at an unknown,
// constant place. Its placement M is the robot base's pose in the
// measuring frame, written as one block [Tx Ty Tz Rx Ry Rz] (translation
// first, R = Rx Ry Rz): a point p in base coordinates is measured as M p.
// Its starting value is the closed-form registration (eq. 9-15) of the
// nominal model's tool points onto the measured ones; it is then refined
// together with the robot.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/measurement.hpp"
#include "error/error.hpp"
#include "estimation/least_squares.hpp"
#include "kinematics/block_decomposition.hpp"

namespace kinsynth {

// Names of the placement's parameters in the augmented model.
inline constexpr const char* placement_parameter_names[6] = {"mTx", "mTy", "mTz", "mRx", "mRy", "mRz"};

// The robot with the measuring frame's block in front of its base; the six
// placement parameters come last in Model::parameters.
Model with_measuring_frame(const Model& robot, const BlockValues& placement);
// The placement of a model made by with_measuring_frame from `params`.
BlockValues placement_of(const Model& augmented, const Eigen::VectorXd& params);

// The closed-form placement: nominal tool points registered onto the
// measured positions (rigid, mu = 1), each point weighted as the fit
// weighs its position coordinates (coordinate_weights). Throws InputError when the
// points do not spread or the rotation sits at the block's gimbal lock.
BlockValues register_measuring_frame(const Model& robot, const Observations& obs, double* rms_residual = nullptr);

struct ParameterEstimate {
  std::string name;
  Motion motion = Motion::Translation;
  double nominal = 0, estimate = 0, sigma = 0;  // SI; sigma NaN when not identifiable
  bool placement = false;                       // a measuring-frame parameter
};

struct CalibrationOptions {
  // solver.loss.kind chooses the loss; its scale is `loss_scale` when given,
  // otherwise robust_scale() of the residuals at the plain least-squares
  // estimate, from which the robust fit then starts.
  runtime::IdentificationOptions solver;
  std::optional<double> loss_scale;
  // A robot parameter that moved further than this from nominal is warned
  // about: geometric errors of a built arm are millimetres and tenths of a
  // degree, so 20 mm or 5 deg means a wrong model, data or local optimum.
  double length_bound = 0.020;
  double angle_bound = 5.0 * 3.14159265358979323846 / 180.0;
};

struct CalibrationResult {
  MeasurementKind kind = MeasurementKind::Position;
  EstimationSummary estimation;  // over the model that was fitted (augmented for relative rigs)
  Model fitted;                  // that model, at its starting values
  Model calibrated;              // the robot alone with its estimated values
  std::optional<BlockValues> placement, placement_start;
  double registration_rms = 0;   // relative rigs: RMS of the closed-form placement fit
  // Robust loss: the plain least-squares fit it started from, and whether
  // its scale was estimated (robust_scale.hpp) rather than given.
  std::optional<EstimationSummary> plain;
  bool loss_scale_estimated = false;
  double robust_sigma = 0;       // 1.4826 MAD of the plain fit's residual coordinates, when estimated
  // The plain fit's residuals are rounding (at_rounding_level): noise-free
  // data; a robust loss is not applied.
  bool rounding_level = false;
  std::vector<ParameterEstimate> parameters;  // robot ones, then the placement
  std::vector<std::string> warnings;
};

CalibrationResult calibrate(const Model& robot, MeasurementKind kind, const Observations& obs,
                            const CalibrationOptions& options = {});

}  // namespace kinsynth
