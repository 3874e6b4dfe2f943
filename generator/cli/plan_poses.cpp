// kinsynth plan MODEL --poses N: N poses chosen from candidates for the
// chosen design criterion, compared with N random candidates and with the
// per-axis product plan, and optionally written as a plan file.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <numeric>
#include <random>

#include <fmt/format.h>

#include "analysis/joint_sampling.hpp"
#include "analysis/seeded_random.hpp"
#include "cli/command_error.hpp"
#include "cli/option_values.hpp"
#include "cli/placement_text.hpp"
#include "cli/quantity_list.hpp"
#include "cli/output_file.hpp"
#include "cli/plan_options.hpp"
#include "cli/plan_report.hpp"
#include "error/error.hpp"
#include "estimation/calibration.hpp"
#include "estimation/camera_view.hpp"
#include "estimation/experiment_design.hpp"
#include "io/measurement_file.hpp"
#include "estimation/plan_quality.hpp"
#include "estimation/pose_selection.hpp"
#include "model/notation.hpp"
#include "report/html_report.hpp"
#include "report/plan_json.hpp"

namespace kinsynth::cli {
namespace {

Eigen::MatrixXd columns_of(const Eigen::MatrixXd& q, const std::vector<Eigen::Index>& which) {
  Eigen::MatrixXd out(q.rows(), static_cast<Eigen::Index>(which.size()));
  for (std::size_t k = 0; k < which.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = q.col(which[k]);
  return out;
}

// --placement, --field-of-view, --max-tilt, --distance, --inverse-poses: the
// view, when any is given. Throws CommandError for a view without a
// relative rig or without the placement it is seen from.
std::optional<CameraView> camera_view(const PlanOptions& o, MeasurementKind kind) {
  if (o.field_of_view.empty() && o.max_tilt.empty() && o.distance.empty() && !o.inverse_poses) {
    if (!o.placement.empty())
      throw CommandError("--placement: give what the rig sees too (--field-of-view, --max-tilt or --distance)");
    return std::nullopt;
  }
  if (!is_relative(kind))
    throw CommandError("--field-of-view, --max-tilt, --distance, --inverse-poses: for a rig at an unknown place "
                       "(--measure relative-position or relative-pose)");
  if (o.placement.empty())
    throw CommandError("--field-of-view, --max-tilt, --distance: give the rig's nominal --placement x,y,z,rx,ry,rz (the "
                       "robot base in the measuring frame, as simulate takes it) to see the candidates from");
  if (o.inverse_poses && observed_quantity(kind) != Measurement::Pose)
    throw CommandError("--inverse-poses: a camera on the flange measures poses (--measure relative-pose)");
  CameraView view;
  view.camera_on_end = o.inverse_poses;
  const auto angle = [](const std::string& text, const char* option, double largest) {
    const double a = parse_single_quantity(text, Motion::Rotation, option);
    if (!(a > 0 && a <= largest))
      throw CommandError(fmt::format("{}: an angle in (0, {:g} deg], got '{}'", option, largest * 180 / std::numbers::pi, text),
                         {.option = option, .value = text});
    return a;
  };
  if (!o.field_of_view.empty()) view.field_of_view = angle(o.field_of_view, "--field-of-view", 2 * std::numbers::pi);
  if (!o.max_tilt.empty()) view.max_tilt = angle(o.max_tilt, "--max-tilt", std::numbers::pi / 2);
  if (!o.distance.empty()) {
    const std::vector<QuantityText> d = parse_quantity_list(o.distance, "--distance");
    const auto metres = [&](const QuantityText& v) {
      if (v.dimension && *v.dimension != Motion::Translation)
        throw CommandError("--distance: lengths expected, got '" + o.distance + "'",
                           {.option = "--distance", .value = o.distance});
      return v.value * v.to_si;
    };
    if (d.size() != 2 || !(metres(d[0]) >= 0) || !(metres(d[1]) > metres(d[0])))
      throw CommandError("--distance: the nearest and the farthest distance, e.g. 0.3m,1.2m; got '" + o.distance + "'",
                         {.option = "--distance", .value = o.distance});
    view.min_distance = metres(d[0]);
    view.max_distance = metres(d[1]);
  }
  return view;
}

// The candidates, and with a view how many poses were looked at for them.
struct Candidates {
  Eigen::MatrixXd q;
  long looked_at = 0;  // 0 without a view
};

// --candidates: a positive count, or else a file; with a view, those in view
// (random ones drawn until there are as many in view, or refused).
Candidates candidate_poses(const PlanOptions& o, const Model& model, MeasurementKind kind) {
  const std::optional<CameraView> view = camera_view(o, kind);
  std::optional<Model> rigged;
  if (view) rigged = with_measuring_frame(model, parse_placement(o.placement, "--placement"));
  const std::string& c = o.candidates;
  const bool count = !c.empty() && std::all_of(c.begin(), c.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (c.empty() || count) {
    long m = c.empty() ? std::max(1000L, 20L * o.poses) : std::strtol(c.c_str(), nullptr, 10);
    if (c.size() > 7 || m > 1'000'000)
      throw CommandError("--candidates " + c + ": at most 1000000 random candidates");
    if (m < o.poses) throw CommandError(fmt::format("--candidates {}: fewer candidates than --poses {}", m, o.poses));
    if (!view) return {sample_configurations(model, static_cast<int>(m), o.rig.seed)};
    // Draws of m configurations, each from its own seed, until m are in view:
    // at most 100 draws, so that a view nothing reaches is refused, not
    // searched for ever.
    Eigen::MatrixXd seen(static_cast<Eigen::Index>(model.dof()), 0);
    long drawn = 0;
    for (int round = 0; round < 100 && seen.cols() < m; ++round) {
      const Eigen::MatrixXd drawn_now = sample_configurations(model, static_cast<int>(m), o.rig.seed + 7919u * round);
      const Eigen::MatrixXd in_view = columns_of(drawn_now, configurations_in_view(*rigged, drawn_now, *view));
      drawn += m;
      const Eigen::Index take = std::min<Eigen::Index>(in_view.cols(), m - seen.cols());
      seen.conservativeResize(Eigen::NoChange, seen.cols() + take);
      seen.rightCols(take) = in_view.leftCols(take);
    }
    if (seen.cols() < o.poses)
      throw CommandError(fmt::format("only {} of {} random configurations are in view, fewer than --poses {}: widen "
                                     "--field-of-view, --max-tilt or --distance, or check --placement",
                                     seen.cols(), drawn, o.poses));
    return {seen, drawn};
  }
  Eigen::MatrixXd q = load_configurations(model, c);
  const Eigen::Index given = q.cols();
  if (view) {
    q = columns_of(q, configurations_in_view(*rigged, q, *view));
    if (q.cols() < o.poses)
      throw CommandError(fmt::format("--candidates {}: {} of its {} poses are in view, fewer than --poses {}", c,
                                     q.cols(), given, o.poses));
  }
  if (q.cols() < o.poses)
    throw CommandError(fmt::format("--candidates {}: {} poses, fewer than --poses {}", c, q.cols(), o.poses));
  return {q, view ? static_cast<long>(given) : 0L};
}


// Prints the criterion as it improves: the greedy start, each sweep's end,
// and exchanges at most once a second so that long runs show progress.
class ProgressPrinter {
 public:
  ProgressPrinter(std::string_view criterion, std::ostream& out) : name_(criterion), out_(&out), last_(Clock::now()) {}
  void operator()(const PoseSelectionProgress& p) {
    using P = PoseSelectionProgress::Phase;
    if (p.phase == P::Greedy) {
      (*out_) << fmt::format("greedy D-optimal start: {} poses, {} = {:.6g}\n", p.poses, name_, p.value);
    } else if (p.phase == P::SweepDone) {
      (*out_) << fmt::format("exchange sweep {}: {} exchanges so far, {} = {:.6g}\n", p.sweep, p.exchanges, name_,
                               p.value);
    } else if (Clock::now() - last_ > std::chrono::seconds(1)) {
      (*out_) << fmt::format("  sweep {}, pose {}/{}: {} exchanges, {} = {:.6g}\n", p.sweep, p.slot + 1, p.poses,
                               p.exchanges, name_, p.value);
    } else {
      return;
    }
    out_->flush();
    last_ = Clock::now();
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string name_;
  std::ostream* out_;
  Clock::time_point last_;
};

std::string sigma_text(const PlanQuality& q, std::size_t c) {
  if (!q.identifiable) return fmt::format("{:>12}", "-");
  return fmt::format("{:>12.4g}", q.sigma[static_cast<Eigen::Index>(c)] * 1e3);
}


// Singular values of J with unit-norm columns, chosen and random plans,
// and the rank threshold; the predicted sigma of every parameter.
void write_report(const PlanOptions& o, const PlanSetting& s, const PoseSelection& selection, const PlanQuality& chosen,
                  const PlanQuality& random, const std::optional<PlanQuality>& product) {
  HtmlReport r(fmt::format("kinsynth plan {}: {} poses, criterion {}", o.model.path, o.poses, o.criterion));
  r.paragraph(fmt::format("Model {} ({} measured), {} estimated quantities. {} The greedy D-optimal start reached {:.6g}; "
                          "{} exchanges in {} sweeps reached {:.6g}.",
                          format_chain(s.model), measurement_name(s.spec.kind), chosen.column_names.size(),
                          design_criterion_meaning(*parse_design_criterion(o.criterion)), selection.greedy_value,
                          selection.exchanges, selection.sweeps, selection.value));
  ReportTable plans{{"plan", "poses", "criterion " + o.criterion, "condition number", "rank"}, {}};
  auto row = [&](const std::string& name, const PlanQuality& q) {
    plans.rows.push_back({name, std::to_string(q.configurations), report_number(q.criterion), report_number(q.condition),
                          fmt::format("{}/{}", q.rank.rank, q.column_names.size())});
  };
  row("chosen", chosen);
  row("random", random);
  if (product) row("product", *product);
  r.heading("Plans compared");
  r.table(plans);

  add_plan_comparison(r, {"chosen", chosen}, {"random", random}, s.sigma);
  write_report_directory(r, o.report);
}

}  // namespace

void run_pose_plan(const PlanOptions& o, const PlanSetting& s) {
  const auto criterion = parse_design_criterion(o.criterion);
  if (!criterion) throw CommandError("--criterion: unknown criterion '" + o.criterion + "' (expected d, a or e)");
  const Model& model = s.model;
  // With --json stdout carries the JSON alone; the text goes to stderr.
  std::ostream& out = o.json ? std::cerr : std::cout;
  const Candidates found = candidate_poses(o, model, s.spec.kind);
  const Eigen::MatrixXd& candidates = found.q;
  const AggregatedJacobian cj = aggregated_jacobian_at(model, s.spec, candidates);
  const Eigen::Index rows = measurement_rows(observed_quantity(s.spec.kind));
  const RankDecision candidate_rank = decide_rank(cj.J);
  if (candidate_rank.rank < cj.J.cols())
    throw CommandError(fmt::format(
        "the {} candidates do not identify the model's {} unknowns: rank {} (threshold {:.3g} on singular values of "
        "J with unit-norm columns, smallest {:.3g}); give other candidates or reduce the model",
        candidates.cols(), cj.J.cols(), candidate_rank.rank, candidate_rank.threshold,
        candidate_rank.singular_values[candidate_rank.singular_values.size() - 1]));
  const Eigen::VectorXd scale = reference_column_scale(cj.J, rows);

  out << fmt::format("== {} poses from {} candidates{}, {} measured, criterion {}\n   {}\n", o.poses,
                           candidates.cols(),
                           found.looked_at > 0 ? fmt::format(" in view (of {} looked at)", found.looked_at) : "",
                           measurement_name(s.spec.kind), design_criterion_name(*criterion),
                           design_criterion_meaning(*criterion));
  PoseSelectionOptions options;
  options.poses = o.poses;
  options.criterion = *criterion;
  options.max_sweeps = o.max_sweeps;
  ProgressPrinter printer(design_criterion_name(*criterion), out);
  options.progress = std::ref(printer);
  PoseSelection selection;
  try {
    selection = select_poses(cj.J, rows, scale, options);
  } catch (const InputError& e) {
    throw CommandError(std::string("--poses: ") + e.what(), {.option = "--poses", .value = std::to_string(o.poses)});
  }
  out << fmt::format("{} after {} sweeps and {} exchanges: {} = {:.6g} (greedy start {:.6g})\n",
                           selection.converged ? "no exchange improves" : "sweep limit reached", selection.sweeps,
                           selection.exchanges, design_criterion_name(*criterion), selection.value,
                           selection.greedy_value);
  const Eigen::MatrixXd plan = columns_of(candidates, selection.chosen);

  // N random candidates, and the per-axis product plan when it is small enough.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(candidates.cols()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::mt19937_64 rng(o.rig.seed + 1);
  shuffle_seeded(order, rng);
  order.resize(static_cast<std::size_t>(o.poses));
  const Eigen::MatrixXd random = columns_of(candidates, order);

  const PlanQuality chosen = assess_plan(model, s.spec, plan, *criterion, scale, s.sigma);
  const PlanQuality baseline = assess_plan(model, s.spec, random, *criterion, scale, s.sigma);
  std::optional<PlanQuality> product;
  std::string product_note;
  const std::vector<std::size_t> sizes(model.dof(), static_cast<std::size_t>(o.per_axis));
  if (product_plan_size(sizes, o.max_configurations)) {
    std::vector<std::vector<double>> per_joint;
    for (const Joint& j : model.joints) per_joint.push_back(optimal_axis_readings(j.type, o.per_axis, j.lower, j.upper));
    product = assess_plan(model, s.spec, product_plan(per_joint, o.max_configurations), *criterion, scale, s.sigma);
  } else {
    product_note = fmt::format("product plan of {} readings per joint: more than --max-configurations {}, not evaluated\n",
                               o.per_axis, o.max_configurations);
  }

  out << fmt::format("\n{:<22} {:>8} {:>14} {:>14} {:>10}\n", "plan", "poses", design_criterion_name(*criterion),
                           "cond", "rank");
  auto row = [&](const std::string& name, const PlanQuality& q) {
    out << fmt::format("{:<22} {:>8} {:>14.6g} {:>14.4g} {:>6}/{}\n", name, q.configurations, q.criterion,
                             q.condition, q.rank.rank, q.column_names.size());
  };
  row("chosen", chosen);
  row("random", baseline);
  if (product) row(fmt::format("product {}^{}", o.per_axis, model.dof()), *product);
  out << product_note;
  if (!chosen.identifiable) throw CommandError("the chosen poses do not identify the model: choose more poses");

  out << fmt::format("\npredicted standard deviation (eq. 28, sigma = {:.3g} mm), mm or mrad:\n", s.sigma * 1e3);
  // The product plan has more poses; scaled by sqrt(M / N) its sigma is what
  // N poses of the same kind would give, which compares plans per pose.
  const double per_pose = product ? std::sqrt(static_cast<double>(product->configurations) / o.poses) : 1.0;
  out << fmt::format("  {:<8} {:>12} {:>12}{}\n", "param", "chosen", "random",
                           product ? fmt::format(" {:>12} {:>14}", "product", fmt::format("product@{}", o.poses)) : "");
  for (std::size_t c = 0; c < chosen.column_names.size(); ++c) {
    std::string line = fmt::format("  {:<8} {} {}", chosen.column_names[c], sigma_text(chosen, c), sigma_text(baseline, c));
    if (product) {
      line += " " + sigma_text(*product, c);
      line += product->identifiable
                  ? fmt::format(" {:>14.4g}", product->sigma[static_cast<Eigen::Index>(c)] * 1e3 * per_pose)
                  : fmt::format(" {:>14}", "-");
    }
    out << line << "\n";
  }
  if (product) out << fmt::format("  (product@{}: the product plan's sigma x sqrt({} / {}), per pose)\n", o.poses,
                                        product->configurations, o.poses);
  if (baseline.identifiable)
    out << fmt::format("worst sigma: chosen {:.4g}, random {:.4g}; random/chosen per parameter {:.2f}x to {:.2f}x\n",
                             chosen.sigma.maxCoeff() * 1e3, baseline.sigma.maxCoeff() * 1e3,
                             baseline.sigma.cwiseQuotient(chosen.sigma).minCoeff(),
                             baseline.sigma.cwiseQuotient(chosen.sigma).maxCoeff());

  if (!o.report.empty()) write_report(o, s, selection, chosen, baseline, product);
  if (o.json) {
    PlanDocument d{&model, std::string(measurement_name(s.spec.kind)), o.criterion, s.sigma,
                   static_cast<long>(candidates.cols()), &selection, &plan, {{"chosen", &chosen}, {"random", &baseline}}};
    if (product) d.plans.emplace_back("product", &*product);
    std::cout << plan_json(d);
  }
  if (!o.out.empty()) {
    const std::string comment = fmt::format("kinsynth plan: {} poses for {} measurements of {}, criterion {} = {:.6g}",
                                            o.poses, measurement_name(s.spec.kind),
                                            model.name.empty() ? "the model" : model.name,
                                            design_criterion_name(*criterion), selection.value);
    write_output_file(o.out, format_configurations(model, plan, comment), o.force);
    out << "wrote the plan's " << o.poses << " poses to " << o.out << "\n";
  }
}

}  // namespace kinsynth::cli
