// kinsynth study fig1|fig2: the paper's simulation studies (sections 6.1, 7)
// as a table, CSV data and a gnuplot figure.
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <tuple>

#include <CLI/CLI.hpp>

#include "cli/command_builder.hpp"
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/option_values.hpp"
#include "report/gnuplot.hpp"
#include "report/html_report.hpp"
#include "cli/output_file.hpp"
#include "estimation/studies.hpp"
#include "report/study_json.hpp"
#include "model/notation.hpp"
#include "parse/parser.hpp"

namespace kinsynth::cli {
namespace {

struct StudyOptions {
  std::string which;
  int runs = -1;  // default per study
  std::uint64_t seed = 1;
  std::string out;
  std::string report;
  std::string range, stroke;  // fig1: the joints' allowed ranges
  bool force = false, json = false;
};

// Where the text report goes: stdout, or nowhere with --json, whose stdout
// is the document alone (a stream without a buffer drops what it is given).
std::ostream& text_out(const StudyOptions& o) {
  static std::ostream nowhere(nullptr);
  return o.json ? nowhere : std::cout;
}

void write_report(const StudyOptions& o, const HtmlReport& r) {
  if (o.report.empty()) return;
  write_report_directory(r, o.report);
}

std::filesystem::path output_dir(const StudyOptions& o) {
  const std::filesystem::path dir(o.out);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw CommandError("--out: cannot create directory '" + o.out + "': " + error.message());
  return dir;
}

// --out DIR: the study's data as NAME.csv and its gnuplot figure as NAME.svg.
void write_figure_files(const StudyOptions& o, const std::string& name, const std::string& csv,
                        const std::string& gnuplot_script) {
  if (o.out.empty()) return;
  const std::filesystem::path dir = output_dir(o);
  write_output_file(dir / (name + ".csv"), csv, o.force);
  plot_svg(dir / (name + ".svg"), gnuplot_script);
  (o.json ? std::cerr : std::cout) << "wrote " << (dir / (name + ".csv")).string() << " and " << (dir / (name + ".svg")).string() << "\n";
}

void fig1(const StudyOptions& o) {
  AxisStudyOptions a;
  a.seed = o.seed;
  if (o.runs >= 0) a.runs = o.runs;
  if (!o.range.empty()) {
    std::tie(a.revolute_lower, a.revolute_upper) = parse_interval(o.range, Motion::Rotation, "--range");
    // A full turn or more puts readings at both ends on the same angle.
    if (a.revolute_upper - a.revolute_lower >= 2 * std::numbers::pi - 1e-12)
      throw CommandError("--range " + o.range + ": the range must be less than a full turn (360 deg): its ends "
                         "would be the same angle");
  }
  if (!o.stroke.empty()) std::tie(a.prismatic_lower, a.prismatic_upper) = parse_interval(o.stroke, Motion::Translation, "--stroke");
  const bool range_given = !o.range.empty() || !o.stroke.empty();
  text_out(o) << fmt::format(
      "== Fig. 1: axis direction error eps_w (x 1e3 rad) against the number of readings n (paper 6.1)\n"
      "{} (the scan does not give them): Rz(q) within [{:.6g}, {:.6g}] deg (--range) with the tool point at r = {} m;\n"
      "Tz(q) over a stroke of [{}, {}] m (--stroke); sigma = {} mm per coordinate; known = uniform over the range, ends "
      "included;\nproposed = eq. (26') / half of the readings at each end. Predicted by eq. (25, 27); 'sim' = RMS over "
      "{} simulated axis identifications (seed {}).\n",
      range_given ? "joint ranges" : "assumed joint ranges, the defaults", a.revolute_lower * 180 / std::numbers::pi,
      a.revolute_upper * 180 / std::numbers::pi, a.radius, a.prismatic_lower, a.prismatic_upper, a.sigma * 1e3, a.runs,
      a.seed);
  const std::vector<AxisStudyRow> rows = axis_plan_study(a);
  if (o.json) std::cout << axis_study_json(a, rows) << "\n";
  text_out(o) << fmt::format("{:>3} | {:>8} {:>8} {:>6} {:>8} {:>8} | {:>8} {:>8} {:>6} {:>8} {:>8}\n", "n", "Rz known",
                           "proposed", "gain", "sim kn.", "sim pr.", "Tz known", "proposed", "gain", "sim kn.", "sim pr.");
  std::string csv =
      "# kinsynth study fig1: eps_w in rad\nn, rz_known, rz_proposed, rz_known_sim, rz_proposed_sim, tz_known, "
      "tz_proposed, tz_known_sim, tz_proposed_sim\n";
  for (const AxisStudyRow& r : rows) {
    text_out(o) << fmt::format("{:>3} | {:>8.4f} {:>8.4f} {:>5.2f}x {:>8.4f} {:>8.4f} | {:>8.4f} {:>8.4f} {:>5.2f}x {:>8.4f} {:>8.4f}\n",
                             r.n, r.revolute_known * 1e3, r.revolute_proposed * 1e3, r.revolute_known / r.revolute_proposed,
                             r.revolute_known_sim * 1e3, r.revolute_proposed_sim * 1e3, r.prismatic_known * 1e3,
                             r.prismatic_proposed * 1e3, r.prismatic_known / r.prismatic_proposed,
                             r.prismatic_known_sim * 1e3, r.prismatic_proposed_sim * 1e3);
    csv += fmt::format("{}, {}, {}, {}, {}, {}, {}, {}, {}\n", r.n, format_number(r.revolute_known),
                       format_number(r.revolute_proposed), format_number(r.revolute_known_sim),
                       format_number(r.revolute_proposed_sim), format_number(r.prismatic_known),
                       format_number(r.prismatic_proposed), format_number(r.prismatic_known_sim),
                       format_number(r.prismatic_proposed_sim));
  }
  if (!o.report.empty()) {
    HtmlReport r("kinsynth study fig1: axis direction error against the number of readings");
    r.paragraph(fmt::format("Allowed joint ranges ({}; the paper's scan does not give them): Rz(q) within [{:.6g}, "
                            "{:.6g}] deg (--range), r = {} m; Tz(q) over [{}, {}] m (--stroke); sigma = {} mm; {} "
                            "simulated identifications per point (seed {}). eps_w x 1e3 rad.",
                            range_given ? "as given" : "assumed: the defaults",
                            a.revolute_lower * 180 / std::numbers::pi, a.revolute_upper * 180 / std::numbers::pi,
                            a.radius, a.prismatic_lower, a.prismatic_upper, a.sigma * 1e3, a.runs, a.seed));
    ReportTable t{{"n", "Rz known", "Rz proposed", "Rz sim known", "Rz sim proposed", "Tz known", "Tz proposed",
                   "Tz sim known", "Tz sim proposed"},
                  {}};
    std::string data;
    for (const AxisStudyRow& x : rows) {
      const std::vector<double> v{x.revolute_known, x.revolute_proposed, x.revolute_known_sim, x.revolute_proposed_sim,
                                  x.prismatic_known, x.prismatic_proposed, x.prismatic_known_sim, x.prismatic_proposed_sim};
      std::vector<std::string> cells{std::to_string(x.n)};
      data += std::to_string(x.n);
      for (double e : v) {
        cells.push_back(report_number(e * 1e3));
        data += " " + report_number(e * 1e3);
      }
      data += "\n";
      t.rows.push_back(cells);
    }
    r.table(t);
    r.figure({"fig1", "Predicted (lines) and simulated (points) eps_w, known (1) against proposed (2) plans.", data,
              "set grid\nset key top right\nset xlabel 'number of readings n'\nset ylabel 'eps_w x 10^3'\n"
              "plot 'fig1.dat' using 1:2 with lines lw 2 title 'Rz known (1)', '' using 1:3 with lines lw 2 title "
              "'Rz proposed (2)', '' using 1:6 with lines lw 2 title 'Tz known (1)', '' using 1:7 with lines lw 2 "
              "title 'Tz proposed (2)', '' using 1:4 with points pt 1 title 'simulated', '' using 1:5 with points pt 1 "
              "notitle, '' using 1:8 with points pt 1 notitle, '' using 1:9 with points pt 1 notitle\n"});
    write_report(o, r);
  }
  write_figure_files(o, "fig1", csv,
           "set datafile separator ','\nset key top right\nset grid\nset xlabel 'number of readings n'\n"
           "set ylabel 'eps_{/Symbol w} x 10^3'\nset title 'Fig. 1: axis direction error, known (1) vs proposed (2) plan'\n"
           "plot 'fig1.csv' using 1:($2*1e3) with linespoints title 'Rz(q) known (1)', "
           "'' using 1:($3*1e3) with linespoints title 'Rz(q) proposed (2)', "
           "'' using 1:($6*1e3) with linespoints title 'Tz(q) known (1)', "
           "'' using 1:($7*1e3) with linespoints title 'Tz(q) proposed (2)', "
           "'' using 1:($3*1e3):(0) with points pt 6 notitle\n");
}

void fig2(const StudyOptions& o) {
  ScaraStudyOptions s;
  s.seed = o.seed;
  if (o.runs >= 0) s.runs = o.runs;
  if (s.runs < 2) throw CommandError("--runs: fig2 needs at least 2 runs");
  text_out(o) << fmt::format(
      "== Fig. 2: RMS estimation error of the SCARA's six parameters (paper 7), {} runs, seed {}\n"
      "planar RzRz, a1 = 250 mm, a2 = 160 mm, base offsets x0 (Tx0), y0 (Ty0); 16 position measurements, sigma = {} "
      "mm;\nplan A (known): {{0,30,60,90}}^2 deg; plan B (proposed): {{+90,-90}}^2 deg, each combination 4 times.\n"
      "'offset' columns: the same runs with a constant ({}, {}) mm added to every measurement.\n",
      s.runs, s.seed, s.sigma * 1e3, s.offset.x() * 1e3, s.offset.y() * 1e3);
  const ScaraStudy r = scara_plan_study(parse_model(scara_planar_model_text, "section 7"), s);
  if (o.json) std::cout << scara_study_json(s, r) << "\n";
  text_out(o) << fmt::format("{:<5} {:>10} {:>10} {:>7} | {:>10} {:>10} {:>7} | {:>10} {:>10}\n", "param", "RMS A", "RMS B",
                           "A/B", "pred. A", "pred. B", "A/B", "A offset", "B offset");
  std::string csv = "# kinsynth study fig2: RMS errors in m and rad\nparameter, rms_a, rms_b, predicted_a, predicted_b, "
                    "rms_a_offset, rms_b_offset\n";
  for (std::size_t c = 0; c < r.names.size(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    const bool length = r.names[c][0] == 'T';
    const double u = 1e3;  // mm or mrad
    text_out(o) << fmt::format("{:<5} {:>10.4f} {:>10.4f} {:>6.2f}x | {:>10.4f} {:>10.4f} {:>6.2f}x | {:>10.4f} {:>10.4f} {}\n",
                             r.names[c], r.rms_known[i] * u, r.rms_proposed[i] * u, r.rms_known[i] / r.rms_proposed[i],
                             r.predicted_known[i] * u, r.predicted_proposed[i] * u,
                             r.predicted_known[i] / r.predicted_proposed[i], r.rms_known_offset[i] * u,
                             r.rms_proposed_offset[i] * u, length ? "mm" : "mrad");
    csv += fmt::format("{}, {}, {}, {}, {}, {}, {}\n", r.names[c], format_number(r.rms_known[i]),
                       format_number(r.rms_proposed[i]), format_number(r.predicted_known[i]),
                       format_number(r.predicted_proposed[i]), format_number(r.rms_known_offset[i]),
                       format_number(r.rms_proposed_offset[i]));
  }
  text_out(o) << fmt::format(
      "constant offset: the robot parameters (dq1, Tx1, dq2, Tx2) changed by at most {:.3g} (m or rad) over all runs;\n"
      "the base offsets took it up: mean change of Tx0 {:.4f} mm, Ty0 {:.4f} mm\n",
      r.largest_robot_change, r.base_change.x() * 1e3, r.base_change.y() * 1e3);
  if (!o.report.empty()) {
    HtmlReport rep("kinsynth study fig2: SCARA parameter errors, plans A and B");
    rep.paragraph(fmt::format("{} runs, seed {}, sigma = {} mm, 16 position measurements per plan. Plan A (known) "
                              "{{0,30,60,90}}^2 deg, plan B (proposed) {{+90,-90}}^2 deg. Errors in mm or mrad. A "
                              "constant offset of ({}, {}) mm changed the robot parameters by at most {:.3g}.",
                              s.runs, s.seed, s.sigma * 1e3, s.offset.x() * 1e3, s.offset.y() * 1e3,
                              r.largest_robot_change));
    ReportTable t{{"parameter", "RMS A", "RMS B", "A/B", "predicted A", "predicted B", "A/B predicted", "A offset",
                   "B offset"},
                  {}};
    std::string data;
    for (std::size_t c = 0; c < r.names.size(); ++c) {
      const auto i = static_cast<Eigen::Index>(c);
      t.rows.push_back({r.names[c], report_number(r.rms_known[i] * 1e3), report_number(r.rms_proposed[i] * 1e3),
                        report_number(r.rms_known[i] / r.rms_proposed[i]), report_number(r.predicted_known[i] * 1e3),
                        report_number(r.predicted_proposed[i] * 1e3),
                        report_number(r.predicted_known[i] / r.predicted_proposed[i]),
                        report_number(r.rms_known_offset[i] * 1e3), report_number(r.rms_proposed_offset[i] * 1e3)});
      data += fmt::format("{} {} {} {} {}\n", r.names[c], report_number(r.predicted_known[i] * 1e3),
                          report_number(r.rms_known[i] * 1e3), report_number(r.predicted_proposed[i] * 1e3),
                          report_number(r.rms_proposed[i] * 1e3));
    }
    rep.table(t);
    rep.figure({"fig2", "Predicted (eq. 28) against empirical (RMS over the runs) accuracy of every parameter, plans A and B.",
                data,
                "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
                "set grid ytics\nset key top left\nset ylabel 'error (mm or mrad)'\n"
                "plot 'fig2.dat' using 2:xtic(1) title 'A predicted', '' using 3 title 'A empirical', '' using 4 title "
                "'B predicted', '' using 5 title 'B empirical'\n"});
    write_report(o, rep);
  }
  write_figure_files(o, "fig2", csv,
           "set datafile separator ','\nset style data histograms\nset style histogram clustered gap 1\n"
           "set style fill solid 0.8 border -1\nset key top left\nset grid ytics\nset ylabel 'RMS error (mm or mrad)'\n"
           "set title 'Fig. 2: parameter estimation error, plan A (known) vs plan B (proposed)'\n"
           "plot 'fig2.csv' using ($2*1e3):xtic(1) title 'plan A (known)', '' using ($3*1e3) title 'plan B (proposed)'\n");
}

void bind_options(CommandBuilder& cmd, StudyOptions& o) {
  cmd.bind({{"WHICH", &o.which}, {"--runs", &o.runs}, {"--seed", &o.seed}, {"--out", &o.out},
             {"--report", &o.report}, {"--range", &o.range}, {"--stroke", &o.stroke}, {"--force", &o.force},
             {"--json", &o.json}});
}

void run(const StudyOptions& o) {
  if (o.which == "fig1")
    fig1(o);
  else if (o.which == "fig2" && (!o.range.empty() || !o.stroke.empty()))
    throw CommandError("--range and --stroke set fig1's joint ranges; fig2 uses the paper's SCARA plans A and B");
  else if (o.which == "fig2")
    fig2(o);
  else
    throw CommandError("study: unknown study '" + o.which + "' (expected fig1 or fig2)");
}

}  // namespace

void register_study(CLI::App& app) { add_command(app, "study", bind_options, run); }

}  // namespace kinsynth::cli
