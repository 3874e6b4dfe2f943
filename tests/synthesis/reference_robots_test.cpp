// Every reference robot x every measurement type x both methods: the reduced
// model's count equals the paper's closed form, its own rank and the
// complete model's rank; it prints and parses back to itself; the two
// methods agree on the count.
#include <doctest/doctest.h>

#include <string>

#include "kinematics/forward.hpp"
#include "parse/parser.hpp"
#include "io/printer.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

const char* const kRobots[] = {"planar2r", "scara", "puma560", "stanford", "arm7"};
const MeasurementKind kKinds[] = {MeasurementKind::Pose, MeasurementKind::Position, MeasurementKind::RelativePose,
                                  MeasurementKind::RelativePosition};

Model robot(const std::string& name) { return load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"); }

// s of eq. (20): 1 when the last joint is revolute and its axis passes
// through the tool point (the reference robots have no longer such run).
// Computed from the nominal model's own frames, independently of the
// synthesis code.
int singular_pairs(const Model& m) {
  const Joint& last = m.joints.back();
  if (last.type != JointType::Revolute) return 0;
  std::vector<Eigen::Isometry3d> frames;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dof()));
  chain_frames(m, q, m.nominal_parameters(), frames);
  std::size_t k = 0;
  for (std::size_t i = 0; i < m.factors.size(); ++i)
    if (m.factors[i].kind == Factor::Kind::Joint) k = i;
  const Eigen::Vector3d axis = frames[k].linear().col(static_cast<int>(last.axis));
  const Eigen::Vector3d tool = frames.back() * m.tool_point_or_origin();
  // 1e-9 m: the tool points are given in whole millimetres on or off the axis.
  return axis.cross(tool - frames[k].translation()).norm() < 1e-9 ? 1 : 0;
}

// Paper eqs. (20), (22), (24) and N = 6 + 4r + 2p for the full pose.
int closed_form_count(const Model& m, MeasurementKind kind) {
  int r = 0, p = 0;
  for (const Joint& j : m.joints) (j.type == JointType::Revolute ? r : p) += 1;
  const int s = singular_pairs(m);
  switch (kind) {
    case MeasurementKind::Pose: return 6 + 4 * r + 2 * p;
    case MeasurementKind::Position: return 3 + 4 * r + 2 * p - 2 * s;
    case MeasurementKind::RelativePose: return 4 * r + 2 * p;
    case MeasurementKind::RelativePosition: return 4 * r + 2 * p - 3 - 2 * s;
  }
  return -1;
}

SynthesisResult run(const Model& m, MeasurementKind kind, SynthesisMethod method) {
  MeasurementSpec spec;
  spec.kind = kind;
  SynthesisOptions o;
  o.method = method;
  return synthesize(m, spec, o);
}

}  // namespace

TEST_CASE("reduced models of the reference robots are complete and irreducible") {
  for (const char* name : kRobots) {
    const Model nominal = robot(name);
    for (MeasurementKind kind : kKinds) {
      const int expected = closed_form_count(nominal, kind);
      int counts[2] = {0, 0};
      for (SynthesisMethod method : {SynthesisMethod::Rules, SynthesisMethod::Columns}) {
        CAPTURE(name);
        CAPTURE(measurement_name(kind));
        CAPTURE(method_name(method));
        const SynthesisResult r = run(nominal, kind, method);
        CHECK(r.proof.parameters == expected);
        CHECK(r.proof.own_rank == r.proof.parameters);
        CHECK(r.proof.complete_rank == r.proof.parameters);
        if (is_relative(kind)) CHECK(r.proof.measuring_frame_rank == 6);
        // The result is a model file every other command reads.
        CHECK(parse_model(print_model(r.reduced), "reduced.kin") == r.reduced);
        // The rules alone reach the reduction; the numeric guard finds nothing.
        if (method == SynthesisMethod::Rules) CHECK(r.numerically_completed == 0);
        counts[method == SynthesisMethod::Rules ? 0 : 1] = r.proof.parameters;
      }
      CHECK(counts[0] == counts[1]);
    }
  }
}

TEST_CASE("the PUMA-560 counts quoted by the paper") {
  // Paper 5.4 and 5.5: 25 with the symmetric tool (tool point on axis 6),
  // 27 with an asymmetric one; 19 and 21 under relative position measurements.
  const Model puma = robot("puma560");
  CHECK(run(puma, MeasurementKind::Position, SynthesisMethod::Rules).proof.parameters == 25);
  CHECK(run(puma, MeasurementKind::RelativePosition, SynthesisMethod::Rules).proof.parameters == 19);
  MeasurementSpec offset_tool;
  offset_tool.tool_point = Eigen::Vector3d(0.05, 0.0, 0.1);
  for (auto [kind, count] : {std::pair{MeasurementKind::Position, 27}, std::pair{MeasurementKind::RelativePosition, 21}}) {
    offset_tool.kind = kind;
    for (SynthesisMethod method : {SynthesisMethod::Rules, SynthesisMethod::Columns}) {
      SynthesisOptions o;
      o.method = method;
      CAPTURE(method_name(method));
      const SynthesisResult r = synthesize(puma, offset_tool, o);
      CHECK(r.proof.holds());
      CHECK(r.proof.parameters == count);
    }
  }
}

TEST_CASE("the full-pose rules keep every joint") {
  for (const char* name : kRobots) {
    CAPTURE(name);
    const SynthesisResult r = run(robot(name), MeasurementKind::Pose, SynthesisMethod::Rules);
    for (const Joint& j : r.reduced.joints) CHECK_FALSE(r.reduced.parameters[j.offset].fixed);
  }
}

TEST_CASE("a tool point on the last axis fixes that joint's offset (singular pair)") {
  // Paper 5.4: with the tool point on axis 6 the offset of q6 does not move
  // it; the PUMA-560's position model keeps 25 = 27 - 2 parameters.
  const SynthesisResult r = run(robot("puma560"), MeasurementKind::Position, SynthesisMethod::Rules);
  const auto dq6 = r.reduced.find_parameter("dq6");
  REQUIRE(dq6);
  CHECK(r.reduced.parameters[*dq6].fixed);
}
