// kinsynth plan MODEL: measurement plans (paper section 6). Per-axis
// D-optimal readings and their product plan, or with --poses N a plan of N
// poses chosen from candidates (plan_poses.cpp).
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/option_values.hpp"
#include "cli/output_file.hpp"
#include "cli/plan_options.hpp"
#include "cli/plan_report.hpp"
#include "report/synthesis_report.hpp"
#include "estimation/axis_radius.hpp"
#include "estimation/experiment_design.hpp"
#include "estimation/plan_quality.hpp"
#include "model/notation.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {
namespace {

std::string readings_text(const std::vector<double>& q, JointType type) {
  std::string out;
  for (double v : q) {
    if (!out.empty()) out += ", ";
    out += type == JointType::Revolute ? fmt::format("{:.1f}", v * 180 / std::numbers::pi) : fmt::format("{:.4f}", v);
  }
  return out + (type == JointType::Revolute ? " deg" : " m");
}

// The rank evidence of a plan that does not identify its model.
std::string rank_evidence(const PlanQuality& q) {
  std::string s = fmt::format("rank {} of {} columns (singular values of J with unit-norm columns above {:.3g} count;",
                              q.rank.rank, q.column_names.size(), q.rank.threshold);
  const Eigen::Index n = q.rank.singular_values.size();
  for (Eigen::Index k = std::max<Eigen::Index>(0, q.rank.rank - 2); k < n; ++k)
    s += fmt::format(" s{} = {:.3g}", k + 1, q.rank.singular_values[k]);
  return s + ")";
}

void run_axis_plans(const PlanOptions& o, const PlanSetting& setting) {
  const Model& model = setting.model;
  const double sigma = setting.sigma;
  // The size of the product is known from the counts alone: refuse before
  // any per-axis plan is optimised.
  const std::vector<std::size_t> sizes(model.dof(), static_cast<std::size_t>(o.per_axis));
  if (!product_plan_size(sizes, o.max_configurations))
    throw CommandError(fmt::format(
        "--per-axis {}: the product plan would have {}^{} = {:.3g} configurations, more than --max-configurations {}; "
        "use fewer readings per joint, or --poses N",
        o.per_axis, o.per_axis, model.dof(), std::pow(static_cast<double>(o.per_axis), static_cast<double>(model.dof())),
        o.max_configurations));

  const auto n = static_cast<Eigen::Index>(model.dof());
  Eigen::VectorXd reference(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    reference[j] = 0.5 * (joint.lower + joint.upper);
  }
  std::cout << fmt::format("== Axis plans, {} readings per joint (paper 6.1), sigma = {:.3g} mm\n", o.per_axis, sigma * 1e3);
  std::vector<std::vector<double>> optimal, uniform;
  ReportTable axes{{"joint", "D-optimal readings", "uniform readings", "eps_w D-optimal (mrad)", "eps_w uniform (mrad)"},
                   {}};
  for (std::size_t j = 0; j < model.dof(); ++j) {
    const Joint& joint = model.joints[j];
    optimal.push_back(optimal_axis_readings(joint.type, o.per_axis, joint.lower, joint.upper));
    uniform.push_back(uniform_axis_readings(joint.type, o.per_axis, joint.lower, joint.upper));
    std::cout << fmt::format("{}: D-optimal  {}\n{}  uniform    {}\n", joint.variable, readings_text(optimal.back(), joint.type),
                             std::string(joint.variable.size(), ' '), readings_text(uniform.back(), joint.type));
    const double r = joint.type == JointType::Revolute ? tool_point_axis_radius(model, j, reference) : 0.0;
    axes.rows.push_back({joint.variable, readings_text(optimal.back(), joint.type),
                         readings_text(uniform.back(), joint.type), "-", "-"});
    if (joint.type == JointType::Revolute && r < 1e-9) {
      std::cout << "    the tool point lies on this axis: its direction cannot be identified from the tool point\n";
      continue;
    }
    const double e_opt = axis_orientation_error(joint.type, optimal.back(), r, sigma);
    const double e_uni = axis_orientation_error(joint.type, uniform.back(), r, sigma);
    axes.rows.back()[3] = report_number(e_opt * 1e3);
    axes.rows.back()[4] = report_number(e_uni * 1e3);
    std::cout << fmt::format("    axis direction error eps_w: {:.3g} mrad (D-optimal) vs {:.3g} mrad (uniform): {:.2f}x lower{}\n",
                             e_opt * 1e3, e_uni * 1e3, e_uni / e_opt,
                             joint.type == JointType::Revolute ? fmt::format(", radius {:.3f} m", r) : "");
  }

  const Eigen::MatrixXd opt_plan = product_plan(optimal, o.max_configurations);
  const Eigen::MatrixXd uni_plan = product_plan(uniform, o.max_configurations);
  std::cout << fmt::format("\n== Product plan for the geometric parameters (paper 6.2): {} configurations\n", opt_plan.cols());
  const AggregatedJacobian probe = aggregated_jacobian_at(model, setting.spec, opt_plan.leftCols(1));
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(probe.J.cols());
  const PlanQuality q_opt = assess_plan(model, setting.spec, opt_plan, DesignCriterion::D, unit, sigma);
  const PlanQuality q_uni = assess_plan(model, setting.spec, uni_plan, DesignCriterion::D, unit, sigma);
  if (!o.report.empty()) {
    HtmlReport r(fmt::format("kinsynth plan {}: {} readings per joint and their product", o.model.path, o.per_axis));
    r.paragraph(fmt::format("Model {} ({} measured), sigma = {:.3g} mm per coordinate. Per axis (paper 6.1), the "
                            "D-optimal readings against readings spread uniformly over the joint's range; then the "
                            "product of each joint's readings (paper 6.2), {} configurations.",
                            format_chain(model), measurement_name(setting.spec.kind), sigma * 1e3, opt_plan.cols()));
    r.heading("Axis plans");
    r.table(axes);
    ReportTable products{{"product plan", "configurations", "condition number", "rank"}, {}};
    for (const auto& [name, q] : {std::pair<const char*, const PlanQuality*>{"D-optimal", &q_opt}, {"uniform", &q_uni}})
      products.rows.push_back({name, std::to_string(q->configurations), report_number(q->condition),
                               fmt::format("{}/{}", q->rank.rank, q->column_names.size())});
    r.heading("Product plans compared");
    r.table(products);
    add_plan_comparison(r, {"D-optimal", q_opt}, {"uniform", q_uni}, sigma);
    write_report_directory(r, o.report);
  }
  for (const auto* q : {&q_opt, &q_uni}) {
    if (q->identifiable) continue;
    std::cout << fmt::format("the {} product plan does not identify every parameter: {}\n",
                             q == &q_opt ? "D-optimal" : "uniform", rank_evidence(*q));
  }
  if (!q_opt.identifiable || !q_uni.identifiable) {
    std::cout << (o.as_written ? "the model as written has redundant parameters, or the plan is too small: plan for "
                                 "its reduced model (drop --as-written), or use more readings per joint\n"
                               : "use more readings per joint, or --poses N\n");
    if (!q_opt.identifiable) return;
  }
  std::cout << fmt::format("condition number (unit-norm columns): {:.4g} (D-optimal){}\n", q_opt.condition,
                           q_uni.identifiable ? fmt::format(", {:.4g} (uniform)", q_uni.condition) : "");
  std::cout << "predicted standard deviation of each estimated parameter (eq. 28):\n";
  for (std::size_t c = 0; c < q_opt.column_names.size(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    const char* unit_name = q_opt.column_is_length[c] ? "mm  " : "mrad";
    std::string line = fmt::format("  {:<6} {:>10.4g} {} (D-optimal)", q_opt.column_names[c], q_opt.sigma[i] * 1e3, unit_name);
    if (q_uni.identifiable)
      line += fmt::format("  {:>10.4g} {} (uniform)  {:.2f}x", q_uni.sigma[i] * 1e3, unit_name, q_uni.sigma[i] / q_opt.sigma[i]);
    std::cout << line << "\n";
  }
}

void run(const PlanOptions& o) {
  const Model nominal = load_model_argument(o.model);
  if (o.per_axis < 2) throw CommandError("--per-axis: at least 2 readings per joint, got " + std::to_string(o.per_axis));
  if (o.max_configurations < 1)
    throw CommandError("--max-configurations: must be positive, got " + std::to_string(o.max_configurations));
  PlanSetting setting;
  setting.spec = measurement_spec(o.rig, nominal);
  setting.sigma = parse_single_quantity(o.sigma, Motion::Translation, "--sigma");
  if (!(setting.sigma > 0)) throw CommandError("--sigma: must be positive, e.g. 0.2mm");
  setting.model = nominal;
  if (setting.spec.tool_point) setting.model.tool_point = setting.spec.tool_point;
  if (!o.as_written) {
    // As generate does: plan for the complete, irreducible model of the rig,
    // whose parameters have a covariance.
    const SynthesisResult reduced = synthesize(nominal, setting.spec, synthesis_options(o.synthesis, o.rig));
    setting.model = reduced.reduced;
    (o.json ? std::cerr : std::cout) << "reduced model: " << format_chain(setting.model) << "\nproof: " << proof_line(reduced.proof) << "\n\n";
  } else if (!o.synthesis.method.empty() || !o.synthesis.strategy.empty()) {
    throw CommandError("--method and --strategy choose how the model is synthesised; they do not go with --as-written");
  }
  if (o.poses > 0) {
    run_pose_plan(o, setting);
    return;
  }
  if (!o.out.empty()) throw CommandError("--out writes a plan of --poses N; give --poses");
  if (!o.placement.empty() || !o.field_of_view.empty() || !o.max_tilt.empty() || !o.distance.empty() || o.inverse_poses)
    throw CommandError("--placement, --field-of-view, --max-tilt, --distance and --inverse-poses choose among the "
                       "candidates of --poses N; give --poses");
  if (o.json)
    throw CommandError("--json: for plans of --poses N; the per-axis plans' figures are in --report DIR (report.json)");
  run_axis_plans(o, setting);
}

void bind_options(CommandBuilder& cmd, PlanOptions& o) {
  cmd.bind({{"--as-written", &o.as_written}, {"--per-axis", &o.per_axis}, {"--sigma", &o.sigma},
             {"--max-configurations", &o.max_configurations}, {"--poses", &o.poses}, {"--candidates", &o.candidates},
             {"--criterion", &o.criterion}, {"--max-sweeps", &o.max_sweeps}, {"--out", &o.out}, {"--report", &o.report},
             {"--json", &o.json}, {"--force", &o.force}, {"--placement", &o.placement},
             {"--field-of-view", &o.field_of_view}, {"--max-tilt", &o.max_tilt}, {"--distance", &o.distance},
             {"--inverse-poses", &o.inverse_poses}});
  bind_rig_options(cmd, o.rig);
  bind_model_argument(cmd, o.model);
  bind_synthesis_options(cmd, o.synthesis);
}

}  // namespace

void register_plan(CLI::App& app) { add_command(app, "plan", bind_options, run); }

}  // namespace kinsynth::cli
