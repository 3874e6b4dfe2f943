#include "estimation/design_criterion.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace kinsynth {

std::optional<DesignCriterion> parse_design_criterion(std::string_view name) {
  if (name == "d" || name == "D") return DesignCriterion::D;
  if (name == "a" || name == "A") return DesignCriterion::A;
  if (name == "e" || name == "E") return DesignCriterion::E;
  return std::nullopt;
}

std::string_view design_criterion_name(DesignCriterion c) {
  switch (c) {
    case DesignCriterion::D: return "d";
    case DesignCriterion::A: return "a";
    case DesignCriterion::E: return "e";
  }
  return "?";
}

std::string_view design_criterion_meaning(DesignCriterion c) {
  switch (c) {
    case DesignCriterion::D:
      return "D-optimal: maximise log det of the scaled information, i.e. minimise the volume of the parameters' "
             "confidence ellipsoid";
    case DesignCriterion::A:
      return "A-optimal: maximise -trace of the scaled covariance, i.e. minimise the sum of the parameters' scaled "
             "variances";
    case DesignCriterion::E:
      return "E-optimal: maximise the smallest eigenvalue of the scaled information, i.e. minimise the variance of "
             "the worst-determined combination of parameters";
  }
  return "";
}

double design_criterion_value(DesignCriterion c, const Eigen::MatrixXd& m) {
  constexpr double none = -std::numeric_limits<double>::infinity();
  if (m.rows() == 0) return none;
  if (c == DesignCriterion::E) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
    const double lowest = eig.eigenvalues()[0];
    // Below rounding relative to the largest eigenvalue: singular.
    return lowest > 1e-13 * eig.eigenvalues()[m.rows() - 1] ? lowest : none;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() != Eigen::Success) return none;
  const Eigen::VectorXd d = llt.matrixLLT().diagonal();
  // A pivot below 1e-7 of the largest (1e-14 in M) is rank loss, not information.
  if (d.minCoeff() <= 1e-7 * d.maxCoeff()) return none;
  if (c == DesignCriterion::D) return 2.0 * d.array().log().sum();
  const Eigen::MatrixXd inverse = llt.solve(Eigen::MatrixXd::Identity(m.rows(), m.cols()));
  return -inverse.trace();
}

}  // namespace kinsynth
