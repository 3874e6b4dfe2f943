#include "estimation/design_criterion.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace kinsynth {

namespace {
// Each criterion's name, the letter of its classical name in lower case.
constexpr std::pair<DesignCriterion, std::string_view> criterion_names[] = {
    {DesignCriterion::D, "d"}, {DesignCriterion::A, "a"}, {DesignCriterion::E, "e"}};
}  // namespace

std::optional<DesignCriterion> parse_design_criterion(std::string_view name) {
  for (const auto& [criterion, lower] : criterion_names)
    if (name.size() == 1 && (name[0] == lower[0] || name[0] == lower[0] - 'a' + 'A')) return criterion;
  return std::nullopt;
}

std::string_view design_criterion_name(DesignCriterion c) {
  for (const auto& [criterion, name] : criterion_names)
    if (criterion == c) return name;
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
