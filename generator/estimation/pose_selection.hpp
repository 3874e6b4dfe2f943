// Choosing N measurement poses from a candidate set (paper 6.2: optimal
// design maximises a norm of J_a^T J_a). A greedy D-optimal start adds one
// candidate at a time, the one that raises det(M) most; then an exchange
// algorithm in Fedorov's manner visits each chosen pose in turn and replaces
// it by the unchosen candidate that raises the criterion most, until a whole
// sweep improves nothing. Every accepted exchange raises the criterion, so
// the result is never worse than the greedy start.
//
// The selection sees only the stacked identification Jacobian of the
// candidates, `rows` rows per candidate, so it serves every rig: full pose,
// position, and relative measurements with the measuring frame's columns.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "error/error.hpp"
#include "estimation/design_criterion.hpp"

namespace kinsynth {

struct PoseSelectionProgress {
  enum class Phase { Greedy, Exchange, SweepDone } phase = Phase::Greedy;
  int sweep = 0;             // 1-based during the exchange
  int exchanges = 0;         // accepted so far
  int slot = 0;              // the chosen pose being revisited (0-based)
  int poses = 0;             // N
  double value = 0;          // the criterion now
};

struct PoseSelectionOptions {
  int poses = 0;
  DesignCriterion criterion = DesignCriterion::D;
  int max_sweeps = 50;
  // Called after the greedy start, after every accepted exchange and at the
  // end of every sweep.
  std::function<void(const PoseSelectionProgress&)> progress;
};

struct PoseSelection {
  std::vector<Eigen::Index> chosen;  // candidate indices, ascending
  double greedy_value = 0;           // the criterion of the greedy start
  double value = 0;                  // the criterion of the result
  std::vector<double> history;       // greedy value, then the value after each accepted exchange
  int sweeps = 0;
  int exchanges = 0;
  bool converged = false;            // the last sweep found no improving exchange
};

// RMS norm per candidate of every column: the reference sizes s_c of
// design_criterion.hpp. Throws InputError naming a column that is
// zero over every candidate (a parameter no candidate observes).
Eigen::VectorXd reference_column_scale(const Eigen::MatrixXd& J, Eigen::Index rows);

// The criterion of a plan's stacked Jacobian under the given scale.
double plan_criterion(DesignCriterion c, const Eigen::MatrixXd& J, const Eigen::VectorXd& column_scale);

// Throws InputError when there are fewer candidates than poses,
// or fewer measured values than columns.
PoseSelection select_poses(const Eigen::MatrixXd& candidates_J, Eigen::Index rows, const Eigen::VectorXd& column_scale,
                           const PoseSelectionOptions& options);

}  // namespace kinsynth
