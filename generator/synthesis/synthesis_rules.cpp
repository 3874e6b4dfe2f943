#include "synthesis/synthesis_rules.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "synthesis/chain_geometry.hpp"
#include "synthesis/synthesis_error.hpp"

namespace kinsynth {
namespace {

class RuleEngine {
 public:
  RuleEngine(const Model& model, MeasurementKind measurement)
      : model_(model), measurement_(measurement), geometry_(nominal_chain_geometry(model)),
        dropped_(model.parameters.size(), false) {}

  RuleOutcome run() {
    check_adjacent_axes();
    motion_absorbed_in_base_.assign(model_.dof(), false);
    for (std::size_t j = 0; j < model_.dof(); ++j) {
      joint_motion_rule(j);
      motion_absorbed_in_base_[j] = block_of(outcome_.eliminations.back().parameter) == 0;
      after_joint_rule(j);
    }
    if (observed_quantity(measurement_) == Measurement::Position) position_only_rules();
    if (is_relative(measurement_)) relative_rules();
    return std::move(outcome_);
  }

 private:
  std::string joint_name(std::size_t j) const { return model_.joints[j].variable; }
  const MotionLine& axis(std::size_t j) const { return geometry_.joint_line[j]; }
  bool revolute(std::size_t j) const { return model_.joints[j].type == JointType::Revolute; }

  std::size_t block_of(std::size_t parameter) const {
    for (std::size_t b = 0; b < geometry_.blocks.size(); ++b)
      for (std::size_t p : geometry_.blocks[b])
        if (p == parameter) return b;
    return geometry_.blocks.size();
  }

  void drop(std::size_t parameter, std::string reason) {
    dropped_[parameter] = true;
    outcome_.eliminations.push_back({parameter, std::move(reason)});
  }

  // The live term of `block` with the given motion whose direction is closest
  // to `direction`; nullopt when none has a component along it.
  std::optional<std::size_t> closest_term(std::size_t block, Motion motion, const Eigen::Vector3d& direction) const {
    std::optional<std::size_t> best;
    double best_cos = axis_tolerance;
    for (std::size_t p : geometry_.blocks[block]) {
      if (dropped_[p] || geometry_.parameter_line[p].motion != motion) continue;
      const double c = std::abs(geometry_.parameter_line[p].direction.dot(direction));
      if (c > best_cos) {
        best_cos = c;
        best = p;
      }
    }
    return best;
  }
  std::optional<std::size_t> parallel_term(std::size_t block, Motion motion, const Eigen::Vector3d& direction) const {
    const auto p = closest_term(block, motion, direction);
    if (p && are_parallel(geometry_.parameter_line[*p].direction, direction)) return p;
    return std::nullopt;
  }

  [[noreturn]] void oblique(std::size_t a, std::size_t b) const {
    throw SynthesisError(fmt::format(
        "rules method: the axes of {} and {} are neither parallel nor perpendicular (angle {:.6g} deg, "
        "tolerance {:g}); the rules of paper 4.1 do not apply, use --method columns",
        joint_name(a), joint_name(b),
        std::acos(std::clamp(std::abs(axis(a).direction.dot(axis(b).direction)), 0.0, 1.0)) * 180.0 / std::numbers::pi,
        axis_tolerance));
  }

  void check_adjacent_axes() const {
    for (std::size_t j = 1; j < model_.dof(); ++j) {
      const Eigen::Vector3d& a = axis(j - 1).direction;
      const Eigen::Vector3d& b = axis(j).direction;
      if (!are_parallel(a, b) && !are_perpendicular(a, b)) oblique(j - 1, j);
    }
  }

  // A rotation about the line (point, direction) that the model would carry
  // twice: drop a term of `block` or of a block further towards the base
  // that reproduces it. Returns false when the rotation coincides with a
  // joint's own rotation (nothing is dropped then), naming that joint.
  bool absorb_rotation(const Eigen::Vector3d& point, const Eigen::Vector3d& direction, std::size_t block,
                       const std::string& what, std::size_t* coincident_joint = nullptr) {
    for (;;) {
      if (const auto p = parallel_term(block, Motion::Rotation, direction)) {
        drop(*p, what);
        return true;
      }
      if (block == 0)
        throw SynthesisError("rules method: no base term is left to absorb the " + what +
                             "; use --method columns");
      const std::size_t j = block - 1;
      if (!are_parallel(axis(j).direction, direction)) {
        throw SynthesisError(fmt::format(
            "rules method: the {} cannot be absorbed before {} (axis not parallel); use --method columns", what,
            joint_name(j)));
      }
      if (!revolute(j)) {
        // A rotation about a line parallel to a prismatic joint's direction
        // commutes with it: look further towards the base.
        block = j;
        continue;
      }
      // About a line parallel to revolute joint j: the joint's own rotation
      // plus a translation perpendicular to the link between the two lines.
      const Eigen::Vector3d offset = (point - axis(j).point).cross(direction);
      if (offset.norm() < geometry_.coincidence_tolerance) {
        if (coincident_joint) *coincident_joint = j;
        return false;
      }
      absorb_translation(offset.normalized(), block, what + " (parallel to " + joint_name(j) +
                                                         ": the translation perpendicular to the link)");
      return true;
    }
  }

  // A translation along `direction` carried twice: drop the term of `block`
  // along it, or of a block further towards the base when the joints in
  // between commute with it (the parallel case, minimal index).
  void absorb_translation(const Eigen::Vector3d& direction, std::size_t block, const std::string& what) {
    for (;;) {
      if (const auto p = closest_term(block, Motion::Translation, direction)) {
        drop(*p, what);
        return;
      }
      if (block == 0)
        throw SynthesisError("rules method: no base term is left to absorb the " + what + "; use --method columns");
      const std::size_t j = block - 1;
      if (revolute(j) && !are_parallel(axis(j).direction, direction))
        throw SynthesisError(fmt::format(
            "rules method: the {} cannot be absorbed before {}; use --method columns", what, joint_name(j)));
      block = j;
    }
  }

  // The joint's own motion duplicates a term of the block before it.
  void joint_motion_rule(std::size_t j) {
    const MotionLine& a = axis(j);
    if (revolute(j))
      absorb_rotation(a.point, a.direction, j, "rotation about the axis of " + joint_name(j) + ": merges with d" + joint_name(j));
    else
      absorb_translation(a.direction, j, "translation along " + joint_name(j) + ": merges with d" + joint_name(j));
  }

  // Terms right after the joint that commute with it.
  void after_joint_rule(std::size_t j) {
    const std::size_t block = j + 1;
    const MotionLine& a = axis(j);
    const std::string q = joint_name(j);
    if (revolute(j)) {
      if (const auto t = parallel_term(block, Motion::Translation, a.direction))
        drop(*t, "translation along the axis of " + q + ": commutes with the joint, merges into the previous link");
      const auto r = parallel_term(block, Motion::Rotation, a.direction);
      if (!r) {
        if (block < model_.dof()) oblique(j, j + 1);
        throw SynthesisError("rules method: the tool block has no rotation about the axis of " + q +
                             "; use --method columns");
      }
      drop(*r, "rotation about the axis of " + q + ": merges with d" + q);
    } else {
      for (std::size_t p : geometry_.blocks[block])
        if (!dropped_[p] && geometry_.parameter_line[p].motion == Motion::Translation)
          drop(p, "translation after the prismatic joint " + q + ": commutes with it, merges into the previous link");
      const auto r = parallel_term(block, Motion::Rotation, a.direction);
      if (!r) {
        if (block < model_.dof()) oblique(j, j + 1);
        throw SynthesisError("rules method: the tool block has no rotation about the direction of " + q +
                             "; use --method columns");
      }
      drop(*r, "rotation about the direction of " + q + ": commutes with the joint, merges into the previous link");
    }
  }

  // Paper 5.4: drop the tool orientation, then reduce against a virtual
  // revolute link about the last axis direction through the tool point.
  void position_only_rules() {
    const std::size_t tool_block = model_.dof();
    for (std::size_t p : geometry_.blocks[tool_block])
      if (!dropped_[p] && geometry_.parameter_line[p].motion == Motion::Rotation)
        drop(p, "tool orientation: not observed when only the tool point's position is measured");
    if (model_.dof() == 0) return;
    const std::size_t last = model_.dof() - 1;
    std::size_t coincident = 0;
    const bool absorbed =
        absorb_rotation(geometry_.tool_point, axis(last).direction, tool_block,
                        "third tool rotation (virtual link about the axis direction of " + joint_name(last) +
                            " through the tool point)",
                        &coincident);
    if (!absorbed) tool_point_on_axis(coincident);
  }

  // The tool point lies on the axis of joint j (the paper's singular pair,
  // s in eq. 20): the joint's offset no longer moves it, and the rotations
  // about the tool point perpendicular to the axis, which leave it in place,
  // are absorbed in the block before the joint: first by that block's
  // rotations perpendicular to the axis, then by the rules above.
  void tool_point_on_axis(std::size_t j) {
    const std::string q = joint_name(j);
    const std::size_t offset = model_.joints[j].offset;
    if (!dropped_[offset]) drop(offset, "the tool point lies on the axis of " + q + ": its offset does not move the tool point");
    const Eigen::Vector3d& e = axis(j).direction;
    const std::string what = "rotation about the tool point, which lies on the axis of " + q;
    std::vector<Eigen::Vector3d> absorbed;
    for (std::size_t p : geometry_.blocks[j]) {
      const MotionLine& line = geometry_.parameter_line[p];
      if (absorbed.size() == 2 || dropped_[p] || line.motion != Motion::Rotation) continue;
      if (!are_perpendicular(line.direction, e)) continue;
      if (!absorbed.empty() && are_parallel(absorbed.front(), line.direction)) continue;
      drop(p, what + " (perpendicular to it): leaves the tool point in place");
      absorbed.push_back(line.direction);
    }
    if (absorbed.size() == 2) return;
    // The directions perpendicular to the axis that no rotation term of the
    // block carries, each absorbed as a rotation about a line through the tool point.
    std::vector<Eigen::Vector3d> missing;
    if (absorbed.empty()) {
      const Eigen::Vector3d u = e.unitOrthogonal();
      missing = {u, e.cross(u)};
    } else {
      missing = {e.cross(absorbed.front()).normalized()};
    }
    for (const Eigen::Vector3d& d : missing) {
      std::size_t again = 0;
      // On a second axis as well (s = 2): left to the numeric algorithm.
      if (!absorb_rotation(geometry_.tool_point, d, j, what + " (perpendicular to it)", &again)) return;
    }
  }

  // Paper 5.5: six virtual terms of the measuring frame in front of the base
  // reproduce every base term, and so every joint motion that the rules
  // absorbed into the base block (always the first joint's; also a later
  // joint's when the joints before it commute with it, e.g. a prismatic
  // joint parallel to revolute ones): those offsets become fixed.
  void relative_rules() {
    for (std::size_t p : geometry_.blocks[0])
      if (!dropped_[p]) drop(p, "base placement: absorbed by the unknown measuring frame");
    for (std::size_t j = 0; j < model_.dof(); ++j) {
      const std::size_t offset = model_.joints[j].offset;
      if (motion_absorbed_in_base_[j] && !dropped_[offset])
        drop(offset, "offset of " + joint_name(j) +
                         ": its motion is fixed in the unknown measuring frame, which absorbs it");
    }
  }

  const Model& model_;
  MeasurementKind measurement_;
  ChainGeometry geometry_;
  std::vector<bool> dropped_;
  std::vector<bool> motion_absorbed_in_base_;  // per joint
  RuleOutcome outcome_;
};

}  // namespace

RuleOutcome rule_eliminations(const Model& complete, MeasurementKind measurement) {
  return RuleEngine(complete, measurement).run();
}

}  // namespace kinsynth
