#include "cli/plan_report.hpp"

#include <cmath>

#include <fmt/format.h>

namespace kinsynth::cli {

void add_plan_comparison(HtmlReport& r, const NamedPlan& a, const NamedPlan& b, double sigma) {
  std::string sv;
  const Eigen::Index n = a.quality.rank.singular_values.size();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double other = k < b.quality.rank.singular_values.size() ? b.quality.rank.singular_values[k] : std::nan("");
    sv += fmt::format("{} {} {} {}\n", k + 1, report_number(a.quality.rank.singular_values[k]), report_number(other),
                      report_number(a.quality.rank.threshold));
  }
  r.heading("Singular values");
  r.figure({"singular_values",
            "Singular values of the identification Jacobian with unit-norm columns, log scale; a value counts "
            "towards the rank above the threshold (1e-10 of the largest).",
            sv,
            fmt::format("set logscale y\nset grid\nset key bottom left\nset xlabel 'index'\nset ylabel 'singular value'\n"
                        "plot 'singular_values.dat' using 1:2 with linespoints title '{}', '' using 1:3 with "
                        "linespoints title '{}', '' using 1:4 with lines dashtype 2 title 'rank threshold ({})'\n",
                        a.name, b.name, a.name)});

  r.heading("Predicted accuracy (eq. 28)");
  if (!a.quality.identifiable) {
    r.paragraph(fmt::format("The {} plan does not identify every parameter (rank {} of {}): no standard deviations.",
                            a.name, a.quality.rank.rank, a.quality.column_names.size()));
    return;
  }
  ReportTable sigmas{{"parameter", a.name, b.name, "unit"}, {}};
  std::string data;
  for (std::size_t c = 0; c < a.quality.column_names.size(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    const double other = b.quality.identifiable ? b.quality.sigma[i] : std::nan("");
    sigmas.rows.push_back({a.quality.column_names[c], report_number(a.quality.sigma[i] * 1e3),
                           report_number(other * 1e3), a.quality.column_is_length[c] ? "mm" : "mrad"});
    data += fmt::format("{} {} {}\n", a.quality.column_names[c], report_number(a.quality.sigma[i] * 1e3),
                        report_number(other * 1e3));
  }
  r.table(sigmas);
  r.figure({"predicted_sigma",
            fmt::format("Predicted standard deviation of every parameter, sigma = {:.3g} mm (mm or mrad), log scale.",
                        sigma * 1e3),
            data,
            fmt::format("set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 "
                        "border -1\nset logscale y\nset grid ytics\nset xtics rotate by -60\nset ylabel 'sigma (mm or "
                        "mrad)'\nplot 'predicted_sigma.dat' using 2:xtic(1) title '{}', '' using 3 title '{}'\n",
                        a.name, b.name)});
}

}  // namespace kinsynth::cli
