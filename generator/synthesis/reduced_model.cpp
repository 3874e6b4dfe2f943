#include "synthesis/reduced_model.hpp"

#include <algorithm>

#include "model/model_builder.hpp"

namespace kinsynth {
namespace {

std::vector<bool> dropped_flags(const Model& complete, const std::vector<Elimination>& eliminations) {
  std::vector<bool> dropped(complete.parameters.size(), false);
  for (const Elimination& e : eliminations) dropped.at(e.parameter) = true;
  return dropped;
}

bool stays_fixed(const Parameter& p) { return p.role == ParameterRole::JointOffset || p.nominal != 0.0; }

}  // namespace

Model build_reduced_model(const Model& complete, const std::vector<Elimination>& eliminations) {
  const std::vector<bool> dropped = dropped_flags(complete, eliminations);
  ModelBuilder builder(complete.name);
  for (const Factor& f : complete.factors) {
    switch (f.kind) {
      case Factor::Kind::Parameter: {
        const Parameter& p = complete.parameters[f.index];
        const bool drop = dropped[f.index];
        if (drop && !stays_fixed(p)) break;
        builder.add_parameter(p.motion, p.block, p.nominal, drop || p.fixed);
        break;
      }
      case Factor::Kind::Joint: {
        const Joint& j = complete.joints[f.index];
        const Parameter& offset = complete.parameters[j.offset];
        const std::size_t added =
            builder.add_joint(f.motion, j.variable, offset.nominal, dropped[j.offset] || offset.fixed);
        builder.set_limits(added, j.lower, j.upper);
        break;
      }
      case Factor::Kind::Constant:
        builder.add_constant(f.motion, f.value);
        break;
    }
  }
  if (complete.tool_point) builder.set_tool_point(*complete.tool_point);
  return std::move(builder).build();
}

std::vector<EliminatedParameter> describe_eliminations(const Model& complete,
                                                       const std::vector<Elimination>& eliminations) {
  std::vector<Elimination> sorted = eliminations;
  std::sort(sorted.begin(), sorted.end(),
            [](const Elimination& a, const Elimination& b) { return a.parameter < b.parameter; });
  std::vector<EliminatedParameter> out;
  for (const Elimination& e : sorted) {
    const Parameter& p = complete.parameters.at(e.parameter);
    out.push_back({p.name, p.role, p.motion.motion, p.nominal, stays_fixed(p), e.reason});
  }
  return out;
}

}  // namespace kinsynth
