#include "symbolic/symbolic_chain.hpp"

#include <cmath>

#include "model/notation.hpp"
#include "symbolic/elementary_matrix.hpp"
#include "symbolic/number.hpp"

namespace kinsynth::symbolic {
namespace {

double snap(double v, double tolerance) {
  for (double exact : {0.0, 1.0, -1.0})
    if (std::abs(v - exact) <= tolerance) return exact;
  return v;
}

// The name that the angle's sine and cosine are called after.
std::string angle_name(const Model& model, const Factor& f) {
  return f.kind == Factor::Kind::Joint ? model.joints[f.index].variable : model.parameters[f.index].name;
}

}  // namespace

GiNaC::ex symbolic_factor_value(const Model& model, const SymbolicChain& chain, const Factor& f) {
  const auto parameter_value = [&](std::size_t index) -> GiNaC::ex {
    if (chain.parameters[index]) return *chain.parameters[index];
    return number(model.parameters[index].nominal);
  };
  switch (f.kind) {
    case Factor::Kind::Parameter:
      return parameter_value(f.index);
    case Factor::Kind::Joint:
      return chain.joints[f.index] + parameter_value(model.joints[f.index].offset);
    case Factor::Kind::Constant:
      return number(f.value);
  }
  return 0;
}

NumericCosSin numeric_cos_sin(double angle, const SymbolicOptions& options) {
  return {snap(std::cos(angle), options.snap_tolerance), snap(std::sin(angle), options.snap_tolerance)};
}

SymbolicChain build_symbolic_chain(const Model& model, const SymbolicOptions& options) {
  SymbolicChain chain;
  for (const Joint& j : model.joints) {
    chain.joints.emplace_back(j.variable);
    chain.definitions.reserve_name(j.variable);
  }
  for (const Parameter& p : model.parameters) {
    if (p.fixed) {
      chain.parameters.emplace_back(std::nullopt);
    } else {
      chain.parameters.emplace_back(GiNaC::symbol(p.name));
      chain.definitions.reserve_name(p.name);
    }
  }

  GiNaC::matrix frame = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(4));
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    const std::string label = factor_label(model, f);
    chain.factor_labels.push_back(label);
    const GiNaC::ex value = symbolic_factor_value(model, chain, f);

    GiNaC::matrix factor_matrix;
    if (f.motion.motion == Motion::Translation) {
      factor_matrix = translation_matrix(f.motion.axis, value);
    } else if (GiNaC::is_a<GiNaC::numeric>(value)) {
      const NumericCosSin cs = numeric_cos_sin(GiNaC::ex_to<GiNaC::numeric>(value).to_double(), options);
      factor_matrix = rotation_matrix(f.motion.axis, number(cs.cosine), number(cs.sine));
    } else {
      const std::string name = angle_name(model, f);
      const GiNaC::symbol c = chain.definitions.bind_always("c_" + name, GiNaC::cos(value), label);
      const GiNaC::symbol s = chain.definitions.bind_always("s_" + name, GiNaC::sin(value), label);
      chain.trig.push_back({c, s, value, k});
      factor_matrix = rotation_matrix(f.motion.axis, c, s);
    }

    const GiNaC::matrix product = frame.mul(factor_matrix);
    const std::string stem = std::to_string(k + 1);
    for (unsigned i = 0; i < 3; ++i) {
      for (unsigned j = 0; j < 3; ++j)
        frame(i, j) = chain.definitions.bind("R" + stem + "_" + std::to_string(i) + std::to_string(j),
                                             product(i, j), label);
      frame(i, 3) = chain.definitions.bind("p" + stem + "_" + std::to_string(i), product(i, 3), label);
    }
    chain.frames.push_back(frame);
  }
  chain.end_frame = frame;

  const Eigen::Vector3d tool = model.tool_point_or_origin();
  chain.tool_position = GiNaC::matrix(3, 1);
  for (unsigned i = 0; i < 3; ++i) {
    GiNaC::ex entry = frame(i, 3);
    for (unsigned j = 0; j < 3; ++j) entry += frame(i, j) * number(tool[static_cast<int>(j)]);
    chain.tool_position(i, 0) = chain.definitions.bind("tool_" + std::to_string(i), entry, "tool point");
  }
  return chain;
}

}  // namespace kinsynth::symbolic
