// kinsynth derive MODEL: J_a^T J_a and det(J_a^T J_a) in closed form for the
// model measured at m configurations (paper 6.2, eq. 30-31), with the
// conditions for a D-optimal plan that follow from it; as text or LaTeX.
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/option_values.hpp"
#include "model/notation.hpp"
#include "report/derive_json.hpp"
#include "symbolic/information_matrix.hpp"

namespace kinsynth::cli {
namespace {

struct DeriveOptions {
  std::string model;
  std::string measure = "position";
  bool normalise = false;
  bool latex = false;
  bool json = false;
  std::uint64_t max_parameters = 10;
};

template <class T>
std::string text(const T& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}
template <class T>
std::string tex(const T& e) {
  std::ostringstream s;
  s << GiNaC::latex << e;
  return s.str();
}

// One row per line, entries separated by " | ".
std::string rows_text(const GiNaC::matrix& m) {
  std::string out;
  for (unsigned r = 0; r < m.rows(); ++r) {
    out += "  [ ";
    for (unsigned c = 0; c < m.cols(); ++c) out += (c ? " | " : "") + text(m(r, c));
    out += " ]\n";
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

void print_text(const Model& model, const DeriveOptions& o, const symbolic::DerivedInformation& d) {
  std::cout << fmt::format("== J_a^T J_a of {} ({}), {} measured at m configurations (paper 6.2)\n",
                           model.name.empty() ? o.model : model.name, format_chain(model), o.measure);
  std::cout << "columns (estimated parameters): " << joined(d.parameters) << "\n";
  std::vector<std::string> meaning;
  for (std::size_t k = 0; k < d.per_configuration.size(); ++k)
    meaning.push_back(d.per_configuration[k].get_name() + ": " + d.per_configuration_meaning[k]);
  std::cout << "per configuration: " << joined(meaning) << "\n";
  if (!d.lengths.empty()) {
    std::vector<std::string> lengths;
    for (std::size_t k = 0; k < d.lengths.size(); ++k)
      lengths.push_back(fmt::format("{} (nominal {} m)", d.lengths[k].get_name(), format_number(d.length_values[k])));
    std::cout << "nominal lengths kept as symbols: " << joined(lengths)
              << (o.normalise ? "; length errors normalised (dL / L), so they enter like angles" : "") << "\n";
  }
  std::cout << "sums over the plan: m = number of configurations, sum(f) = sum over i of f at configuration i\n\n";
  std::cout << "J(q) at nominal, columns " << joined(d.parameters) << " =\n" << rows_text(d.jacobian) << "\n";
  std::cout << "J_a^T J_a =\n" << rows_text(d.information) << "\n";
  std::cout << "det(J_a^T J_a) = " << text(d.factored) << "\n";
  if (!d.centred.empty()) {
    std::cout << "with the centred moments S(u,v) = sum(u*v) - sum(u) sum(v) / m:\n";
    std::cout << "det(J_a^T J_a) = " << text(d.centred_factored) << "\n";
  }
  std::cout << "\nconditions for the largest determinant (D-optimal plan):\n";
  if (d.conditions.empty()) std::cout << "  none found from the factored form\n";
  for (const auto& c : d.conditions) std::cout << "  - " << c.text << "\n";
}

void print_latex(const Model& model, const DeriveOptions& o, const symbolic::DerivedInformation& d) {
  std::cout << "% kinsynth derive " << o.model << " --measure " << o.measure << (o.normalise ? " --normalise" : "")
            << " --latex\n";
  std::cout << "% columns: " << joined(d.parameters) << "\n";
  std::cout << fmt::format("% model: {}\n", format_chain(model));
  std::cout << "\\begin{align}\n";
  std::cout << "J(q) &= " << tex(d.jacobian) << " \\\\\n";
  std::cout << "J_a^T J_a &= " << tex(d.information) << " \\\\\n";
  std::cout << "\\det(J_a^T J_a) &= " << tex(d.factored);
  if (!d.centred.empty()) std::cout << " \\\\\n &= " << tex(d.centred_factored);
  std::cout << "\n\\end{align}\n";
  if (!d.centred.empty())
    std::cout << "where $S_{u,v} = \\sum_i u_i v_i - \\frac{1}{m}\\sum_i u_i \\sum_i v_i$.\n";
  if (!d.conditions.empty()) {
    std::cout << "\\begin{itemize}\n";
    for (const auto& c : d.conditions) std::cout << "\\item " << c.latex << "\n";
    std::cout << "\\end{itemize}\n";
  }
}

void bind_options(CommandBuilder& cmd, DeriveOptions& o) {
  cmd.bind({{"MODEL", &o.model}, {"--measure", &o.measure}, {"--normalise", &o.normalise}, {"--latex", &o.latex},
             {"--json", &o.json},
             {"--max-parameters", &o.max_parameters}});
}

void run(const DeriveOptions& o) {
  const Model model = load_model_argument(o.model);
  symbolic::InformationOptions options;
  options.orientation_rows = parse_pose_or_position(o.measure, "--measure") == Measurement::Pose;
  options.normalise_lengths = o.normalise;
  options.max_parameters = static_cast<std::size_t>(o.max_parameters);
  const symbolic::DerivedInformation d = symbolic::derive_information(model, options);
  if (o.json && o.latex) throw CommandError("--json and --latex: choose one");
  if (o.json)
    std::cout << derive_json(model, o.measure, o.normalise, d) << "\n";
  else if (o.latex)
    print_latex(model, o, d);
  else
    print_text(model, o, d);
}

}  // namespace

void register_derive(CLI::App& app) { add_command(app, "derive", bind_options, run); }

}  // namespace kinsynth::cli
