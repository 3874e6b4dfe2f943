#include "puma560_inputs.hpp"

#include <random>

#include "parse/parser.hpp"

namespace kinsynth::bench {
namespace {

// The same seed for both models, so both see the same configurations.
Puma560Inputs make_inputs(const char* model_file) {
  Puma560Inputs in;
  in.model = load_model(model_file);
  std::mt19937 rng(20261212);
  for (std::size_t k = 0; k < configuration_count; ++k) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(in.model.dof()));
    for (std::size_t j = 0; j < in.model.dof(); ++j) {
      const Joint& joint = in.model.joints[j];
      q[static_cast<Eigen::Index>(j)] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
    }
    in.configurations.push_back(q);
  }
  // Errors of up to a millimetre or a milliradian, the scale of real
  // calibration; fixed parameters stay at nominal, where the generated code
  // has folded them in.
  in.parameters = in.model.nominal_parameters();
  std::uniform_real_distribution<double> error(-1e-3, 1e-3);
  in.free_indices = in.model.free_parameters();
  for (const std::size_t i : in.free_indices) {
    in.parameters[static_cast<Eigen::Index>(i)] += error(rng);
    in.free_parameters.push_back(in.parameters[static_cast<Eigen::Index>(i)]);
  }
  return in;
}

}  // namespace

const Puma560Inputs& puma560_dh_inputs() {
  static const Puma560Inputs inputs = make_inputs(KINSYNTH_PUMA560_MODEL);
  return inputs;
}

const Puma560Inputs& puma560_reduced_inputs() {
  static const Puma560Inputs inputs = make_inputs(KINSYNTH_PUMA560_REDUCED_MODEL);
  return inputs;
}

std::vector<double> packed_configurations() {
  std::vector<double> packed;
  for (const Eigen::VectorXd& q : puma560_dh_inputs().configurations)
    packed.insert(packed.end(), q.data(), q.data() + q.size());
  return packed;
}

}  // namespace kinsynth::bench
