#include "estimation/pose_selection.hpp"
#include "error/error.hpp"
#include "error/internal_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace kinsynth {
namespace {

constexpr double minus_infinity = -std::numeric_limits<double>::infinity();

// An improvement must exceed this, relative to the criterion's size, to be
// accepted: rounding in a recomputed M is about 1e-13 relative, so a smaller
// gain could be noise and would let the exchange cycle.
double improvement_tolerance(double value) { return 1e-9 * std::max(1.0, std::abs(value)); }

// log det of I + W^T W, symmetric positive definite by construction.
double log_det_spd(const Eigen::MatrixXd& g) {
  const Eigen::LLT<Eigen::MatrixXd> llt(g);
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

class Exchange {
 public:
  Exchange(const Eigen::MatrixXd& J, Eigen::Index rows, const Eigen::VectorXd& scale, const PoseSelectionOptions& o)
      : rows_(rows), count_(J.rows() / rows), p_(J.cols()), options_(o) {
    scaled_ = J * scale.cwiseInverse().asDiagonal();
  }

  PoseSelection run() {
    greedy();
    PoseSelection out;
    out.greedy_value = value_;
    out.history.push_back(value_);
    report(PoseSelectionProgress::Phase::Greedy, 0, 0);
    for (int sweep = 1; sweep <= options_.max_sweeps; ++sweep) {
      out.sweeps = sweep;
      int accepted = 0;
      for (std::size_t s = 0; s < chosen_.size(); ++s) {
        if (!improve_slot(s)) continue;
        ++accepted;
        ++out.exchanges;
        out.history.push_back(value_);
        exchanges_ = out.exchanges;
        report(PoseSelectionProgress::Phase::Exchange, sweep, static_cast<int>(s));
      }
      report(PoseSelectionProgress::Phase::SweepDone, sweep, static_cast<int>(chosen_.size()));
      if (accepted == 0) {
        out.converged = true;
        break;
      }
    }
    out.chosen = chosen_;
    std::sort(out.chosen.begin(), out.chosen.end());
    out.value = value_;
    return out;
  }

 private:
  auto block(Eigen::Index candidate) const { return scaled_.middleRows(candidate * rows_, rows_); }

  Eigen::MatrixXd information() const {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(p_, p_);
    for (Eigen::Index c : chosen_) m.noalias() += block(c).transpose() * block(c);
    return m;
  }

  // Greedy D-optimal start: add the candidate that maximises
  // det(M + B^T B) = det(M) det(I + B M^-1 B^T), with M regularised by a
  // small multiple of the identity while it is still singular (fewer poses
  // than columns need). The scaled columns have unit RMS per candidate, so
  // 1e-8 is far below any real information.
  void greedy() {
    Eigen::MatrixXd m = 1e-8 * Eigen::MatrixXd::Identity(p_, p_);
    used_.assign(static_cast<std::size_t>(count_), false);
    for (int k = 0; k < options_.poses; ++k) {
      const Eigen::LLT<Eigen::MatrixXd> llt(m);
      const Eigen::MatrixXd W = llt.matrixL().solve(scaled_.transpose());  // p x (rows * count)
      Eigen::Index best = -1;
      double best_gain = minus_infinity;
      for (Eigen::Index c = 0; c < count_; ++c) {
        if (used_[static_cast<std::size_t>(c)]) continue;
        const auto w = W.middleCols(c * rows_, rows_);
        const Eigen::MatrixXd g = Eigen::MatrixXd::Identity(rows_, rows_) + w.transpose() * w;
        const double gain = log_det_spd(g);
        if (gain > best_gain) {
          best_gain = gain;
          best = c;
        }
      }
      chosen_.push_back(best);
      used_[static_cast<std::size_t>(best)] = true;
      m.noalias() += block(best).transpose() * block(best);
    }
    value_ = design_criterion_value(options_.criterion, information());
  }

  // The best replacement for chosen_[s]; accepted when it raises the
  // criterion by more than the tolerance.
  bool improve_slot(std::size_t s) {
    const Eigen::Index out = chosen_[s];
    const Eigen::MatrixXd without = information() - block(out).transpose() * block(out);
    Eigen::Index best = -1;
    double best_value = value_ + improvement_tolerance(value_);
    const Eigen::LLT<Eigen::MatrixXd> llt(without);
    const bool regular = llt.info() == Eigen::Success &&
                         llt.matrixLLT().diagonal().minCoeff() > 1e-7 * llt.matrixLLT().diagonal().maxCoeff();
    if (regular && options_.criterion != DesignCriterion::E) {
      // Rank-`rows` updates of the remaining information: with L L^T = M_-,
      // W = L^-1 B^T, det(M_- + B^T B) = det(M_-) det(I + W^T W), and by
      // Woodbury trace((M_- + B^T B)^-1) = trace(M_-^-1) - trace((I + W^T W)^-1 Z^T Z), Z = L^-T W.
      const Eigen::MatrixXd W = llt.matrixL().solve(scaled_.transpose());
      const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
      Eigen::MatrixXd Z, inverse;
      if (options_.criterion == DesignCriterion::A) {
        Z = llt.matrixU().solve(W);
        inverse = llt.solve(Eigen::MatrixXd::Identity(p_, p_));
      }
      for (Eigen::Index c = 0; c < count_; ++c) {
        if (used_[static_cast<std::size_t>(c)]) continue;
        const auto w = W.middleCols(c * rows_, rows_);
        const Eigen::MatrixXd g = Eigen::MatrixXd::Identity(rows_, rows_) + w.transpose() * w;
        double v;
        if (options_.criterion == DesignCriterion::D) {
          v = log_det + log_det_spd(g);
        } else {
          const auto z = Z.middleCols(c * rows_, rows_);
          v = -(inverse.trace() - (g.ldlt().solve(z.transpose() * z)).trace());
        }
        if (v > best_value) {
          best_value = v;
          best = c;
        }
      }
    } else {
      for (Eigen::Index c = 0; c < count_; ++c) {
        if (used_[static_cast<std::size_t>(c)]) continue;
        const double v = design_criterion_value(options_.criterion, without + block(c).transpose() * block(c));
        if (v > best_value) {
          best_value = v;
          best = c;
        }
      }
    }
    if (best < 0) return false;
    // Recompute from scratch: the accepted value is the true one, not an
    // update's, so rounding cannot accumulate over many exchanges.
    used_[static_cast<std::size_t>(out)] = false;
    used_[static_cast<std::size_t>(best)] = true;
    chosen_[s] = best;
    const double fresh = design_criterion_value(options_.criterion, information());
    if (!(fresh > value_)) {  // the update overstated the gain: undo
      used_[static_cast<std::size_t>(best)] = false;
      used_[static_cast<std::size_t>(out)] = true;
      chosen_[s] = out;
      return false;
    }
    value_ = fresh;
    return true;
  }

  void report(PoseSelectionProgress::Phase phase, int sweep, int slot) const {
    if (!options_.progress) return;
    PoseSelectionProgress p;
    p.phase = phase;
    p.sweep = sweep;
    p.exchanges = exchanges_;
    p.slot = slot;
    p.poses = options_.poses;
    p.value = value_;
    options_.progress(p);
  }

  Eigen::Index rows_, count_, p_;
  const PoseSelectionOptions& options_;
  Eigen::MatrixXd scaled_;
  std::vector<Eigen::Index> chosen_;
  std::vector<bool> used_;
  double value_ = minus_infinity;
  int exchanges_ = 0;
};

}  // namespace

Eigen::VectorXd reference_column_scale(const Eigen::MatrixXd& J, Eigen::Index rows) {
  const double count = static_cast<double>(J.rows() / rows);
  Eigen::VectorXd s = J.colwise().norm().transpose() / std::sqrt(std::max(count, 1.0));
  const double largest = s.size() > 0 ? s.maxCoeff() : 0.0;
  for (Eigen::Index c = 0; c < s.size(); ++c)
    if (!(s[c] > 1e-12 * largest))
      throw InputError("column " + std::to_string(c + 1) +
                       " of the identification Jacobian is zero at every candidate: no pose observes "
                       "that parameter");
  return s;
}

double plan_criterion(DesignCriterion c, const Eigen::MatrixXd& J, const Eigen::VectorXd& column_scale) {
  const Eigen::MatrixXd scaled = J * column_scale.cwiseInverse().asDiagonal();
  return design_criterion_value(c, scaled.transpose() * scaled);
}

PoseSelection select_poses(const Eigen::MatrixXd& J, Eigen::Index rows, const Eigen::VectorXd& column_scale,
                           const PoseSelectionOptions& options) {
  KINSYNTH_ASSERT_INVARIANT(rows > 0 && J.rows() % rows == 0, "pose selection: rows per pose do not divide J");
  const Eigen::Index count = J.rows() / rows;
  if (options.poses <= 0) throw InputError("pose selection: the number of poses must be positive");
  if (options.poses > count)
    throw InputError("cannot choose " + std::to_string(options.poses) + " poses from " +
                     std::to_string(count) + " candidates");
  if (options.poses * rows < J.cols())
    throw InputError(std::to_string(options.poses) + " poses give " + std::to_string(options.poses * rows) +
                     " measured values for " + std::to_string(J.cols()) + " unknowns; at least " +
                     std::to_string((J.cols() + rows - 1) / rows) + " poses are needed");
  KINSYNTH_ASSERT_INVARIANT(column_scale.size() == J.cols(), "pose selection: one scale per column needed");
  return Exchange(J, rows, column_scale, options).run();
}

}  // namespace kinsynth
