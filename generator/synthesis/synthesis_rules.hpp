// Synthesis by rules (paper sections 4.1, 5.4, 5.5) on the complete model of
// eq. (5), for chains whose adjacent joint axes are parallel or perpendicular.
//
// Every joint j makes some terms of its neighbouring blocks redundant; the
// rules name them from the nominal axis geometry, joint by joint along the
// chain:
//   after joint j (block j): the translation along its axis and the rotation
//     about it (revolute), or every translation and the rotation about it
//     (prismatic), commute with the joint and merge into the block before it
//     or into the joint offset;
//   before joint j (block j-1): the joint's own motion duplicates a term
//     there. Revolute: the rotation about e_j when e_j is perpendicular to
//     e_{j-1}; when parallel, the translation perpendicular to the link.
//     Prismatic: the translation along e_j, searched towards the base while
//     the joints in between commute with it (parallel axes: the one of
//     minimal index).
// Position-only measurements (5.4): the tool block's rotation terms go, and a
// virtual revolute link about e_n through the tool point removes one more
// term by the same rules; when the tool point lies on the last axis (a
// singular pair), that joint's offset is fixed and the two rotations about
// the tool point perpendicular to the axis remove two terms of the block
// before it. Relative measurements (5.5): six virtual terms in
// front of the base absorb the base block and the first joint's offset.
#pragma once

#include <vector>

#include "analysis/measurement.hpp"
#include "model/model.hpp"
#include "synthesis/reduced_model.hpp"

namespace kinsynth {

struct RuleOutcome {
  // A case the rules do not resolve (the tool point on two joint axes, s = 2
  // in eq. 20) leaves "middle" terms for the numeric algorithm (paper 5.4),
  // which synthesize() runs on the rules' survivors.
  std::vector<Elimination> eliminations;
};

// `complete` is complete_model() of the nominal model, with the measurement's
// tool point applied. Throws SynthesisError naming the joints when two
// adjacent axes are neither parallel nor perpendicular.
RuleOutcome rule_eliminations(const Model& complete, MeasurementKind measurement);

}  // namespace kinsynth
