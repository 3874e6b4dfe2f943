#include "analysis_fixtures.hpp"

#include "model/model_builder.hpp"
#include "parse/parser.hpp"

namespace kinsynth::testing {

Model reference_robot(const std::string& name) {
  return load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin");
}

RandomArm random_complete_arm(std::mt19937& rng, int joints) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomArm arm;
  ModelBuilder b("random_arm");
  auto add_block = [&](int block) {
    for (int k = 0; k < 6; ++k) b.add_parameter(elementary_from_index(k), block, k < 3 ? 0.3 * unit(rng) : unit(rng));
  };
  add_block(0);
  for (int j = 1; j <= joints; ++j) {
    const bool revolute = std::uniform_int_distribution<int>(0, 2)(rng) != 0;
    (revolute ? arm.revolute : arm.prismatic)++;
    b.add_joint({revolute ? Motion::Rotation : Motion::Translation, Axis::Z}, "q" + std::to_string(j));
    add_block(j);
  }
  b.set_tool_point({0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng)});
  arm.model = std::move(b).build();
  return arm;
}

}  // namespace kinsynth::testing
