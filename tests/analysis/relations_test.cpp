// Relations on an arm whose constant frames are rotations by (nearly) 90 deg
// and whose joints turn about +-y: the ROS-style UR5. Its null basis has many
// entries at the rounding level, which must neither become pivots nor bind
// identifiable parameters.
#include <doctest/doctest.h>

#include "analysis/identifiability.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

const IdentifiabilityAnalysis& ur5_position() {
  static const IdentifiabilityAnalysis a = analyze_identifiability(
      load_model(std::string(KINSYNTH_SOURCE_DIR) + "/tests/data/urdf/ur5_ros.kin"),
      {MeasurementKind::Position, Eigen::Vector3d(0.01, 0.02, 0.1)}, {{480, 1}, false});
  return a;
}

}  // namespace

TEST_CASE("UR5, position rig: relations bind only semi-identifiable parameters, one per null direction") {
  const IdentifiabilityAnalysis& a = ur5_position();
  // Closed form (20) with r = 6, p = 0 and a tool point off every axis.
  REQUIRE(a.rank() == 27);
  CHECK(static_cast<Eigen::Index>(a.relations.size()) == a.decision.nonzero_columns() - a.rank());
  const auto semi = [&](Eigen::Index c) {
    return a.classification.class_of_column[static_cast<std::size_t>(c)] == ParameterClass::SemiIdentifiable;
  };
  for (const Relation& r : a.relations) {
    CAPTURE(relation_text(r, a.jacobian.column_names));
    CHECK(semi(r.pivot));
    for (const RelationTerm& t : r.terms) CHECK(semi(t.column));
  }
}

TEST_CASE("UR5, position rig: relations are exact null directions with coefficients of the arm's size") {
  const IdentifiabilityAnalysis& a = ur5_position();
  const Eigen::MatrixXd J = a.model_jacobian();
  for (const Relation& r : a.relations) {
    CAPTURE(relation_text(r, a.jacobian.column_names));
    const Eigen::VectorXd L = relation_vector(r, J.cols());
    // |J L| against the size of the terms it sums: rounding is about 1e-15.
    double size = 0.0;
    for (Eigen::Index c = 0; c < J.cols(); ++c) size += std::abs(L[c]) * J.col(c).norm();
    CHECK((J * L).norm() / size < 1e-9);
    // The arm's dependencies trade lengths (below 1 m) and angles through
    // levers no shorter than the tool point's 0.01 m offset, so coefficients
    // stay within 1/0.01 = 100 m/rad (1e3 leaves margin for sums); a pivot
    // of rounding residue gives 1e8 and more.
    for (const RelationTerm& t : r.terms) CHECK(std::abs(t.coefficient) < 1e3);
  }
}

TEST_CASE("UR5, position rig: the base block's Rz and the first joint's offset turn about the same axis") {
  // Rz0 is the base block's last factor and Rz(shoulder_pan_joint) follows
  // it directly: their columns are equal, so the relation is exactly
  // dshoulder_pan_joint = Rz0 (or the reverse), with no other term.
  const IdentifiabilityAnalysis& a = ur5_position();
  bool found = false;
  for (const Relation& r : a.relations) {
    const std::string text = relation_text(r, a.jacobian.column_names);
    if (text == "dshoulder_pan_joint = Rz0") {
      found = true;
      REQUIRE(r.terms.size() == 1);
      CHECK(r.terms[0].coefficient == doctest::Approx(1.0).epsilon(1e-9));
    }
  }
  CHECK(found);
}
