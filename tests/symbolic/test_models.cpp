#include "test_models.hpp"

#include "parse/parser.hpp"
#include "support/random_model.hpp"

namespace kinsynth::testing {

std::vector<Model> reference_robots() {
  std::vector<Model> robots;
  for (const char* name : {"planar2r", "scara", "puma560", "stanford", "arm7"})
    robots.push_back(load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"));
  return robots;
}

Eigen::VectorXd random_parameters(const Model& model, std::mt19937& rng, bool fixed_at_nominal) {
  // 0.05 m or rad: well outside round-off, still the scale of real
  // geometric errors.
  Eigen::VectorXd p = perturbed_parameters(model, rng, 0.05);
  if (fixed_at_nominal)
    for (std::size_t i = 0; i < model.parameter_count(); ++i)
      if (model.parameters[i].fixed) p[static_cast<Eigen::Index>(i)] = model.parameters[i].nominal;
  return p;
}

Model all_parameters_free(Model model) {
  for (Parameter& p : model.parameters) p.fixed = false;
  return model;
}

}  // namespace kinsynth::testing
