// The same measurements of a PUMA-560 (position, the 25 parameters of its
// complete, irreducible model) through three doors: `kinsynth identify`
// as a user runs it, the runtime on the code `kinsynth generate` wrote, and
// the analysis stage's rank of the stacked J_a. One solver, one rank rule:
// the same verdict, the same rank and the same estimates to 1e-9. Then the
// same with configurations that cannot separate the parameters: the same
// refusal and the same deficient rank.
#include <doctest/doctest.h>

#include <fstream>
#include <random>

#include "analysis/rank.hpp"
#include "estimation/least_squares.hpp"
#include "io/measurement_file.hpp"
#include "io/printer.hpp"
#include "kinsynth/runtime/runtime.hpp"
#include "parse/parser.hpp"
#include "puma560_position.hpp"
#include "support/shell_command.hpp"
#include "synthesis/synthesize.hpp"
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

using K = generated::puma560_position::Kinematics;

const Model& reduced() {
  static const Model m =
      synthesize(load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin"), {MeasurementKind::Position, std::nullopt}, {})
          .reduced;
  return m;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// `kinsynth identify` on the model and the data, written to files.
testing::CommandResult identify_from_cli(const Observations& obs, const std::string& name) {
  const std::filesystem::path dir = KINSYNTH_THREE_WAY_SCRATCH_DIR;
  std::filesystem::create_directories(dir);
  const std::string model = (dir / (name + ".kin")).string(), data = (dir / (name + ".csv")).string();
  std::ofstream(model) << print_model(reduced());
  MeasurementTable table;
  table.observations = obs;
  std::ofstream(data) << format_measurements(reduced(), table, name);  // reads back exactly
  return testing::run_command(std::string(KINSYNTH_TOOL) + " identify " + quoted(model) + " --data " + quoted(data) + " --json 2>&1");
}

std::vector<double> json_estimates(const std::string& json) {
  std::vector<double> out;
  for (auto at = json.find("\"estimate\":"); at != std::string::npos; at = json.find("\"estimate\":", at + 1))
    out.push_back(std::stod(json.substr(at + 11)));
  return out;
}

int json_rank(const std::string& json) {
  const auto at = json.find("\"rank\":");
  REQUIRE(at != std::string::npos);
  return std::stoi(json.substr(at + 7));
}

}  // namespace

TEST_CASE("identify, the runtime on generated code and the analysis's rank: the same verdict and estimates") {
  const std::vector<std::size_t> free = reduced().free_parameters();
  REQUIRE(free.size() == static_cast<std::size_t>(K::parameter_count));
  for (int i = 0; i < K::parameter_count; ++i)
    REQUIRE(reduced().parameters[free[static_cast<std::size_t>(i)]].name == K::parameter_names[static_cast<std::size_t>(i)]);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> error(-1e-3, 1e-3);
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  for (int i = 0; i < K::parameter_count; ++i) truth[i] += error(rng);
  const auto q = testing::random_configurations<K>(80, 2.0, rng);
  const auto g = testing::simulate<K>(q, truth, 2e-5, rng);

  runtime::IdentificationWorkspace<K> ws;
  auto fast = testing::nominal<K>();
  const auto summary = runtime::identify_parameters<K>(q, g, fast, ws);
  const Observations obs{q, g, {}, {}, {}, {}};
  const testing::CommandResult cli = identify_from_cli(obs, "three_way");
  INFO(summary.message());
  INFO(cli.output);
  REQUIRE(cli.exit_status == 0);
  CHECK(summary.converged());
  CHECK(cli.output.find("\"converged\":true") != std::string::npos);
  const std::vector<double> estimates = json_estimates(cli.output);
  REQUIRE(estimates.size() == free.size());
  // The CLI prints 17 significant digits, which read back exactly.
  double largest = 0;
  for (int i = 0; i < K::parameter_count; ++i)
    largest = std::max(largest, std::abs(estimates[static_cast<std::size_t>(i)] - fast[i]));
  CHECK(largest < 1e-9);
  // Not trivially equal to the start: the fit moved every run the same way.
  CHECK((fast - testing::nominal<K>()).cwiseAbs().maxCoeff() > 1e-4);
  Eigen::VectorXd params = reduced().nominal_parameters();
  for (int i = 0; i < K::parameter_count; ++i) params[static_cast<Eigen::Index>(free[static_cast<std::size_t>(i)])] = fast[i];
  const RankDecision analysis = decide_rank(stacked_jacobian(reduced(), Measurement::Position, q, params));
  CHECK(analysis.rank == K::parameter_count);
  CHECK(summary.rank.rank == analysis.rank);
  CHECK(json_rank(cli.output) == analysis.rank);
}

TEST_CASE("configurations that cannot separate the parameters: the same refusal and the same rank") {
  // Only q1 and q2 move: the wrist's parameters are not seen apart.
  std::mt19937 rng(9);
  auto q = testing::random_configurations<K>(60, 2.0, rng);
  q.bottomRows(4).setConstant(0.3);
  const auto g = testing::simulate<K>(q, testing::nominal<K>(), 2e-5, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto fast = testing::nominal<K>();
  const auto summary = runtime::identify_parameters<K>(q, g, fast, ws);
  const RankDecision analysis = decide_rank(stacked_jacobian(reduced(), Measurement::Position, q, reduced().nominal_parameters()));
  const Observations obs{q, g, {}, {}, {}, {}};
  const testing::CommandResult cli = identify_from_cli(obs, "three_way_deficient");
  INFO(summary.message());
  INFO(cli.output);
  CHECK(analysis.rank < K::parameter_count);
  CHECK_FALSE(summary.converged());
  CHECK(summary.rank.rank == analysis.rank);
  CHECK(cli.exit_status == 1);
  CHECK(cli.output.find("rank " + std::to_string(analysis.rank) + " of " + std::to_string(K::parameter_count)) !=
        std::string::npos);
}

}  // namespace kinsynth
