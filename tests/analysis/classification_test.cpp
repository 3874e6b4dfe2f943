// Statements 1-3 checked against independent arguments: geometry for the
// non-identifiable parameters, a leave-one-column-out rank test for the
// identifiable ones, and the paper's own relation for the planar arm.
#include <doctest/doctest.h>

#include <set>

#include "analysis/identifiability.hpp"
#include "analysis_fixtures.hpp"

using namespace kinsynth;

namespace {

std::set<std::string> names_of_class(const IdentifiabilityAnalysis& a, ParameterClass c) {
  std::set<std::string> out;
  for (Eigen::Index i = 0; i < a.model_column_count(); ++i)
    if (a.classification.class_of_column[static_cast<std::size_t>(i)] == c) out.insert(a.column_name(i));
  return out;
}

Eigen::MatrixXd without_column(const Eigen::MatrixXd& J, Eigen::Index c) {
  Eigen::MatrixXd out(J.rows(), J.cols() - 1);
  out << J.leftCols(c), J.rightCols(J.cols() - c - 1);
  return out;
}

}  // namespace

TEST_CASE("position-only rig: rotations about axes through the tool point are non-identifiable") {
  // With the measured point at the end frame's origin, Rx2, Ry2 and Rz2 turn
  // the frame about that very point, so they move nothing a position rig sees.
  AnalysisOptions options;
  const IdentifiabilityAnalysis position = analyze_identifiability(
      testing::reference_robot("planar2r"), {MeasurementKind::Position, Eigen::Vector3d::Zero()}, options);
  CHECK(names_of_class(position, ParameterClass::NonIdentifiable) == std::set<std::string>{"Rx2", "Ry2", "Rz2"});
  // The same parameters change the orientation, so a pose rig sees them.
  const IdentifiabilityAnalysis pose =
      analyze_identifiability(testing::reference_robot("planar2r"), {MeasurementKind::Pose, std::nullopt}, options);
  CHECK(names_of_class(pose, ParameterClass::NonIdentifiable).empty());
}

TEST_CASE("relative rig: the base block is absorbed by the unknown measuring frame") {
  const IdentifiabilityAnalysis a = analyze_identifiability(testing::reference_robot("puma560"),
                                                            {MeasurementKind::RelativePose, std::nullopt});
  for (const std::string name : {"Tx0", "Ty0", "Tz0", "Rx0", "Ry0", "Rz0"}) {
    CAPTURE(name);
    CHECK(names_of_class(a, ParameterClass::NonIdentifiable).count(name) == 1);
  }
}

TEST_CASE("Statement 1 against a second method: a parameter is identifiable iff dropping its column lowers the rank") {
  for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
    const IdentifiabilityAnalysis a =
        analyze_identifiability(testing::reference_robot("puma560"), {kind, std::nullopt}, {{200, 4}, false});
    const Eigen::MatrixXd J = a.model_jacobian();
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
      CAPTURE(a.column_name(c));
      const bool lowers = decide_rank(without_column(J, c)).rank == a.rank() - 1;
      CHECK(lowers == (a.classification.class_of_column[static_cast<std::size_t>(c)] == ParameterClass::Identifiable));
    }
  }
}

TEST_CASE("planar 2R: the paper's relation dq2 = Rz0 - 0.25*Ty1 is among the relations") {
  // By hand: turning joint 2 about its axis at 0.25 m along link 1 equals
  // turning about the base axis and shifting by -0.25 along y of link 1.
  const IdentifiabilityAnalysis a =
      analyze_identifiability(testing::reference_robot("planar2r"), {MeasurementKind::Pose, std::nullopt});
  bool found = false;
  for (const Relation& r : a.relations) {
    if (a.column_name(r.pivot) != "dq2") continue;
    found = true;
    REQUIRE(r.terms.size() == 2);
    CHECK(a.column_name(r.terms[0].column) == "Rz0");
    CHECK(r.terms[0].coefficient == doctest::Approx(1.0).epsilon(1e-9));
    CHECK(a.column_name(r.terms[1].column) == "Ty1");
    CHECK(r.terms[1].coefficient == doctest::Approx(-0.25).epsilon(1e-9));
    CHECK(relation_text(r, a.jacobian.column_names) == "dq2 = Rz0 - 0.25*Ty1");
  }
  CHECK(found);
  // Groups are connected components, so every relation stays in one group.
  for (const Relation& r : a.relations)
    for (const RelationTerm& t : r.terms)
      CHECK(a.classification.group_of_column[static_cast<std::size_t>(t.column)] ==
            a.classification.group_of_column[static_cast<std::size_t>(r.pivot)]);
}
