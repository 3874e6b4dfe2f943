#include "support/random_model.hpp"

#include <algorithm>
#include <array>
#include <numbers>
#include <string>

#include "model/model_builder.hpp"

namespace kinsynth::testing {
namespace {

bool chance(std::mt19937& rng, double p) { return std::bernoulli_distribution(p)(rng); }

int uniform_int(std::mt19937& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Elementary random_elementary(std::mt19937& rng) { return elementary_from_index(uniform_int(rng, 0, 5)); }

// Zero often (most error parameters are nominally zero), otherwise a value
// with all 17 significant digits so that printing must round-trip exactly.
double random_nominal(std::mt19937& rng, Motion m) {
  if (chance(rng, 0.4)) return 0.0;
  return m == Motion::Translation ? uniform(rng, -0.8, 0.8) : uniform(rng, -std::numbers::pi, std::numbers::pi);
}

// A non-empty subset of Tx..Rz in a random order (the language keeps the
// written order, it does not sort a block).
std::vector<Elementary> random_block_members(std::mt19937& rng) {
  std::array<int, 6> all{0, 1, 2, 3, 4, 5};
  std::shuffle(all.begin(), all.end(), rng);
  const int count = uniform_int(rng, 1, 6);
  std::vector<Elementary> out;
  for (int i = 0; i < count; ++i) out.push_back(elementary_from_index(all[static_cast<std::size_t>(i)]));
  return out;
}

void add_block(ModelBuilder& b, std::mt19937& rng, int block, const RandomModelOptions& o) {
  const bool whole_block_fixed = chance(rng, o.fixed_probability / 2);
  for (Elementary e : random_block_members(rng))
    b.add_parameter(e, block, random_nominal(rng, e.motion), whole_block_fixed || chance(rng, o.fixed_probability));
}

void maybe_add_constant(ModelBuilder& b, std::mt19937& rng, const RandomModelOptions& o) {
  if (!chance(rng, o.constant_probability)) return;
  const Elementary e = random_elementary(rng);
  b.add_constant(e, random_nominal(rng, e.motion));
}

std::string random_variable(std::mt19937& rng, int joint_number) {
  static const std::array<const char*, 4> stems{"q", "theta", "s", "joint_"};
  return stems[static_cast<std::size_t>(uniform_int(rng, 0, 3))] + std::to_string(joint_number);
}

}  // namespace

Model random_model(std::mt19937& rng, const RandomModelOptions& o) {
  ModelBuilder b("random" + std::to_string(uniform_int(rng, 0, 999)));
  const int joints = uniform_int(rng, o.min_joints, o.max_joints);
  // Single parameters get block indices no block uses, so names never clash.
  int single_block = 100;
  if (chance(rng, 0.7)) add_block(b, rng, 0, o);
  for (int j = 1; j <= joints; ++j) {
    maybe_add_constant(b, rng, o);
    const Elementary e = random_elementary(rng);
    const std::size_t joint =
        b.add_joint(e, random_variable(rng, j), random_nominal(rng, e.motion), chance(rng, o.fixed_probability));
    if (chance(rng, 0.5)) {
      const bool revolute = e.motion == Motion::Rotation;
      const double lo = revolute ? uniform(rng, -3.0, 0.0) : uniform(rng, -0.5, 0.2);
      b.set_limits(joint, lo, lo + (revolute ? uniform(rng, 0.1, 3.0) : uniform(rng, 0.05, 0.8)));
    }
    if (chance(rng, 0.85)) add_block(b, rng, j, o);
    if (chance(rng, 0.2)) {
      const Elementary s = random_elementary(rng);
      b.add_parameter(s, single_block++, random_nominal(rng, s.motion), chance(rng, o.fixed_probability));
    }
  }
  maybe_add_constant(b, rng, o);
  if (chance(rng, o.tool_point_probability))
    b.set_tool_point({uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2)});
  return std::move(b).build();
}

Eigen::VectorXd random_joint_values(const Model& model, std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
  for (std::size_t i = 0; i < model.dof(); ++i)
    q[static_cast<Eigen::Index>(i)] = uniform(rng, model.joints[i].lower, model.joints[i].upper);
  return q;
}

Eigen::VectorXd perturbed_parameters(const Model& model, std::mt19937& rng, double size) {
  Eigen::VectorXd p = model.nominal_parameters();
  for (Eigen::Index i = 0; i < p.size(); ++i) p[i] += uniform(rng, -size, size);
  return p;
}

}  // namespace kinsynth::testing
