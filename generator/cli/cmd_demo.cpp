// kinsynth demo: the main job on the built-in PUMA-560.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/identifiability.hpp"
#include "codegen/generate_code.hpp"
#include "cli/commands.hpp"
#include "estimation/experiment_design.hpp"
#include "estimation/least_squares.hpp"
#include "estimation/plan_comparison.hpp"
#include "estimation/simulation.hpp"
#include "estimation/studies.hpp"
#include "parse/parser.hpp"
#include "cli/model_argument.hpp"
#include "report/describe.hpp"
#include "kinematics/forward.hpp"
#include "report/synthesis_report.hpp"
#include "model/notation.hpp"
#include "synthesis/synthesize.hpp"

namespace kinsynth::cli {
namespace {

// Calibrates a simulated PUMA-560 whose every identifiable parameter is off
// nominal, with the D-optimal plan, and shows what the paper's experiment
// design gains in its SCARA study (section 7).
void demo_calibration(const Model& reduced) {
  std::mt19937_64 rng(7);
  const Eigen::VectorXd truth = perturbed_parameters(reduced, 1e-3, 1e-3, rng);
  std::vector<std::vector<double>> per_joint;
  for (const Joint& j : reduced.joints) per_joint.push_back(optimal_axis_readings(j.type, 3, j.lower, j.upper));
  const Eigen::MatrixXd plan = product_plan(per_joint);
  const double sigma = 0.02e-3;
  const EstimationSummary s =
      estimate_parameters(reduced, Measurement::Position, simulate_observations(reduced, Measurement::Position, plan, truth, sigma, rng));
  const Eigen::MatrixXd check = random_configurations(reduced, 200, rng);
  double nominal_error = 0, calibrated_error = 0;
  for (Eigen::Index i = 0; i < check.cols(); ++i) {
    const Eigen::Vector3d p = measured_pose(reduced, check.col(i), truth).position;
    nominal_error = std::max(nominal_error, (measured_pose(reduced, check.col(i), reduced.nominal_parameters()).position - p).norm());
    calibrated_error = std::max(calibrated_error, (measured_pose(reduced, check.col(i), s.parameters).position - p).norm());
  }
  std::cout << fmt::format(
      "\n== Calibration of a simulated arm (paper 5.3, 6; `kinsynth simulate`, `kinsynth identify`)\n"
      "true parameters off nominal by 1 mm / 1 mrad (normal spread); {} position measurements at the D-optimal "
      "product plan (3 readings per joint), noise {} mm\n{}\n"
      "largest tool position error over 200 other configurations: nominal model {:.3f} mm, calibrated {:.4f} mm\n",
      plan.cols(), sigma * 1e3, s.message, nominal_error * 1e3, calibrated_error * 1e3);

  const Model scara = parse_model(scara_planar_model_text, "section 7");
  const Section7Plans plans = section7_plans();
  const PlanComparison c = compare_plans(scara, Measurement::Position, plans.known, plans.proposed, PlanComparisonOptions{});
  std::cout << "\n== Experiment design, the paper's SCARA study (section 7; `kinsynth plan`)\n"
               "16 measurements, sigma 0.2 mm: known plan {0,30,60,90}^2 deg vs proposed {+90,-90}^2 deg;\n"
               "error gain per parameter, predicted by the covariance (eq. 28) / over 100 simulated identifications:\n";
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    std::cout << fmt::format("  {:<4} {:.2f}x / {:.2f}x\n", c.names[i], c.predicted_a[k] / c.predicted_b[k], c.rms_a[k] / c.rms_b[k]);
  }
}

// The reduced model as straight-line C++: its size and the operation count
// that each generated function states.
void demo_codegen(const Model& reduced) {
  const std::vector<GeneratedFile> files = generate_code(
      reduced, Measurement::Position, {"puma560", "kinsynth generate puma560_position.kin --measure position"});
  std::cout << "\n== Generated code for that model (`kinsynth generate MODEL --measure position --name puma560 "
               "--out DIR`; docs/codegen.md)\n";
  // The header states each function's cost as
  // `inline constexpr support::OperationCount NAME_cost = {sin/cos, multiplications, additions};`.
  const std::string cost_declaration = "inline constexpr support::OperationCount ";
  for (const GeneratedFile& f : files) {
    std::istringstream lines(f.contents);
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
      ++count;
      if (line.rfind(cost_declaration, 0) != 0) continue;
      const std::size_t name_end = line.find("_cost = {");
      int trig = 0, multiplications = 0, additions = 0;
      if (name_end == std::string::npos ||
          std::sscanf(line.c_str() + name_end + 9, "%d, %d, %d", &trig, &multiplications, &additions) != 3)
        continue;
      std::cout << fmt::format("  {}: {} sin/cos, {} multiplications, {} additions\n",
                               line.substr(cost_declaration.size(), name_end - cost_declaration.size()), trig,
                               multiplications, additions);
    }
    std::cout << f.name << ": " << count << " lines, standard library only, no allocation, noexcept\n";
  }
}

}  // namespace

void register_demo(CLI::App& app) {
  CommandBuilder cmd(app, "demo");
  cmd.run([] {
    const Model model = load_model_argument("puma560");
    std::cout << "== PUMA-560 model (built in; `kinsynth show puma560` prints it as a file)\n"
              << "T = " << format_chain(model) << "\n\n"
              << describe_model(model) << "\n";
    constexpr double deg = std::numbers::pi / 180.0;
    Eigen::VectorXd q(6);
    q << 0, -45 * deg, 180 * deg, 0, 45 * deg, 0;
    std::cout << "== Forward kinematics at q = (0, -45, 180, 0, 45, 0) deg\n"
              << describe_pose(forward_kinematics(model, q, model.nominal_parameters()));

    std::cout << "\n== Identifiability of the complete model (paper eq. 5; `kinsynth analyze puma560 --measure ...`)\n";
    for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
      const IdentifiabilityAnalysis a = analyze_identifiability(model, {kind, std::nullopt});
      std::cout << measurement_name(kind) << ": rank " << a.rank() << " of " << a.model_column_count()
                << " parameters; closed form " << a.formula.name << " = " << a.formula.expression << " = "
                << a.formula.value << (a.formula_agrees ? " (agrees)" : " (differs)") << "; gap sigma_" << a.rank()
                << "/sigma_" << a.rank() + 1 << " = " << a.decision.gap << "\n";
    }

    MeasurementSpec position;
    position.kind = MeasurementKind::Position;
    const SynthesisResult reduced = synthesize(model, position, SynthesisOptions{});
    std::cout << "\n== Calibration model for a rig that measures the tool point's position (paper 5.4; "
                 "`kinsynth synthesize puma560 --measure position`)\n"
              << "T = " << format_chain(reduced.reduced) << "\n"
              << "proof: " << proof_line(reduced.proof) << "\n";
    demo_codegen(reduced.reduced);
    demo_calibration(reduced.reduced);
  });
}

}  // namespace kinsynth::cli
