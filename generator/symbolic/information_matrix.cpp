#include "symbolic/information_matrix.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "error/error.hpp"
#include "error/internal_error.hpp"
#include "symbolic/elementary_matrix.hpp"
#include "symbolic/number.hpp"

namespace kinsynth::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::matrix;
using GiNaC::symbol;

// Exact cosine and sine of a nominal angle that is a multiple of 90 degrees.
std::pair<ex, ex> exact_trig(double angle, const std::string& what) {
  const double quarter = angle / (std::numbers::pi / 2);
  const double k = std::round(quarter);
  if (std::abs(quarter - k) > 1e-12)
    throw InputError("derive: the nominal angle of " + what +
                     " is not a multiple of 90 deg; its sine and cosine would not be exact");
  const int turn = ((static_cast<int>(k) % 4) + 4) % 4;
  static const int cosines[4] = {1, 0, -1, 0}, sines[4] = {0, 1, 0, -1};
  return {cosines[turn], sines[turn]};
}

class Deriver {
 public:
  Deriver(const Model& model, const InformationOptions& options) : model_(model), options_(options) {}

  DerivedInformation run() {
    const std::vector<std::size_t> free = model_.free_parameters();
    if (free.size() > options_.max_parameters)
      throw InputError("derive: " + std::to_string(free.size()) + " parameters to estimate, more than " +
                       std::to_string(options_.max_parameters) +
                       " (the closed-form determinant grows too fast); derive for a smaller model");
    for (std::size_t p : free) {
      out_.parameters.push_back(model_.parameters[p].name);
      eps_.emplace_back("eps_" + model_.parameters[p].name);
    }
    joint_symbols();
    const matrix frame = forward();
    jacobian(frame, free);
    rename_tool_coordinates(frame);
    information();
    out_.determinant = GiNaC::expand(out_.information.determinant());
    out_.factored = GiNaC::factor(out_.determinant);
    centre();
    conditions();
    return out_;
  }

 private:
  void joint_symbols() {
    for (const Joint& j : model_.joints) {
      if (j.type == JointType::Revolute) {
        const symbol c("c_" + j.variable, "\\cos " + tex_variable(j.variable));
        const symbol s("s_" + j.variable, "\\sin " + tex_variable(j.variable));
        out_.per_configuration.push_back(c);
        out_.per_configuration_meaning.push_back("cos(" + j.variable + ")");
        out_.per_configuration.push_back(s);
        out_.per_configuration_meaning.push_back("sin(" + j.variable + ")");
        trig_.push_back({c, s});
        joint_value_.push_back(std::nullopt);
      } else {
        const symbol q(j.variable, tex_variable(j.variable));
        out_.per_configuration.push_back(q);
        out_.per_configuration_meaning.push_back(j.variable);
        joint_value_.push_back(q);
      }
    }
  }

  static std::string tex_variable(const std::string& v) {
    std::size_t k = v.size();
    while (k > 0 && std::isdigit(static_cast<unsigned char>(v[k - 1]))) --k;
    return k < v.size() && k > 0 ? v.substr(0, k) + "_{" + v.substr(k) + "}" : v;
  }

  ex epsilon_of(std::size_t parameter) const {
    const std::vector<std::size_t> free = model_.free_parameters();
    for (std::size_t c = 0; c < free.size(); ++c)
      if (free[c] == parameter) return eps_[c];
    return 0;
  }

  // The nominal value of a parameter: a symbol for a non-zero length, else
  // the exact number.
  ex nominal(std::size_t parameter) {
    const Parameter& p = model_.parameters[parameter];
    if (p.motion.motion == Motion::Translation && p.nominal != 0.0) {
      auto it = length_of_.find(parameter);
      if (it == length_of_.end()) {
        out_.lengths.emplace_back(p.name);
        out_.length_values.push_back(p.nominal);
        it = length_of_.emplace(parameter, out_.lengths.size() - 1).first;
      }
      return out_.lengths[it->second];
    }
    return number(p.nominal);
  }

  matrix rotation(Axis axis, const ex& c, const ex& s) { return rotation_matrix(axis, c, s); }

  // T with every non-fixed parameter at nominal + eps.
  matrix forward() {
    matrix frame = ex_to<matrix>(GiNaC::unit_matrix(4));
    for (const Factor& f : model_.factors) {
      matrix m;
      if (f.kind == Factor::Kind::Constant) {
        if (f.motion.motion == Motion::Translation) {
          m = translation_matrix(f.motion.axis, number(f.value));
        } else {
          const auto [c, s] = exact_trig(f.value, "a constant rotation");
          m = rotation(f.motion.axis, c, s);
        }
      } else if (f.kind == Factor::Kind::Parameter) {
        const ex e = epsilon_of(f.index);
        if (f.motion.motion == Motion::Translation) {
          m = translation_matrix(f.motion.axis, nominal(f.index) + e);
        } else {
          const auto [c, s] = exact_trig(model_.parameters[f.index].nominal, model_.parameters[f.index].name);
          m = rotation(f.motion.axis, c, s).mul(rotation(f.motion.axis, GiNaC::cos(e), GiNaC::sin(e)));
        }
      } else {
        const Joint& j = model_.joints[f.index];
        const ex e = epsilon_of(j.offset);
        if (j.type == JointType::Prismatic) {
          m = translation_matrix(f.motion.axis, *joint_value_[f.index] + nominal(j.offset) + e);
        } else {
          std::size_t t = 0;
          for (std::size_t k = 0; k < f.index; ++k) t += model_.joints[k].type == JointType::Revolute;
          const auto [c0, s0] = exact_trig(model_.parameters[j.offset].nominal, model_.parameters[j.offset].name);
          m = rotation(f.motion.axis, trig_[t].first, trig_[t].second)
                  .mul(rotation(f.motion.axis, c0, s0))
                  .mul(rotation(f.motion.axis, GiNaC::cos(e), GiNaC::sin(e)));
        }
      }
      frame = frame.mul(m);
    }
    return frame;
  }

  // sin^2 -> 1 - cos^2 for every revolute joint, expanded: a canonical
  // polynomial in which cos^2 + sin^2 is 1.
  ex canonical(const ex& e) const {
    ex r = GiNaC::expand(e);
    for (const auto& [c, s] : trig_) r = GiNaC::expand(r.subs(GiNaC::pow(s, 2) == 1 - GiNaC::pow(c, 2), GiNaC::subs_options::algebraic));
    return r;
  }

  ex at_nominal(const ex& e) const {
    GiNaC::exmap zero;
    for (const symbol& s : eps_) zero[s] = 0;
    return e.subs(zero);
  }

  void jacobian(const matrix& frame, const std::vector<std::size_t>& free) {
    const Eigen::Vector3d tool = model_.tool_point_or_origin();
    matrix position(3, 1), rotation_at(3, 3);
    for (unsigned i = 0; i < 3; ++i) {
      ex p = frame(i, 3);
      for (unsigned j = 0; j < 3; ++j) p += frame(i, j) * number(tool[static_cast<int>(j)]);
      position(i, 0) = p;
      for (unsigned j = 0; j < 3; ++j) rotation_at(i, j) = canonical(at_nominal(frame(i, j)));
    }
    const unsigned rows = options_.orientation_rows ? 6 : 3;
    out_.jacobian = matrix(rows, static_cast<unsigned>(free.size()));
    for (std::size_t c = 0; c < free.size(); ++c) {
      const auto col = static_cast<unsigned>(c);
      ex scale = 1;
      if (options_.normalise_lengths) {
        const Parameter& p = model_.parameters[free[c]];
        if (p.motion.motion == Motion::Translation && p.nominal != 0.0) scale = nominal(free[c]);
      }
      for (unsigned i = 0; i < 3; ++i) out_.jacobian(i, col) = canonical(scale * at_nominal(position(i, 0).diff(eps_[c])));
      if (options_.orientation_rows) {
        // skew(d_omega) = dR R^T at nominal.
        matrix d(3, 3);
        for (unsigned i = 0; i < 3; ++i)
          for (unsigned j = 0; j < 3; ++j) d(i, j) = at_nominal(frame(i, j).diff(eps_[c]));
        const matrix w = d.mul(rotation_at.transpose());
        out_.jacobian(3, col) = canonical(scale * w(2, 1));
        out_.jacobian(4, col) = canonical(scale * w(0, 2));
        out_.jacobian(5, col) = canonical(scale * w(1, 0));
      }
    }
    tool_position_ = matrix(3, 1);
    for (unsigned i = 0; i < 3; ++i) tool_position_(i, 0) = canonical(at_nominal(position(i, 0)));
  }

  // A prismatic joint whose value is exactly a coordinate of the nominal
  // tool point (chain 29: x = q1, y = q2) is written as that coordinate.
  void rename_tool_coordinates(const matrix&) {
    static const char* names[3] = {"x", "y", "z"};
    GiNaC::exmap rename;
    for (std::size_t k = 0; k < out_.per_configuration.size(); ++k) {
      for (unsigned i = 0; i < 3; ++i) {
        if (!(tool_position_(i, 0) - out_.per_configuration[k]).is_zero()) continue;
        const symbol coordinate(names[i], names[i]);
        rename[out_.per_configuration[k]] = coordinate;
        out_.per_configuration_meaning[k] =
            std::string(names[i]) + " (tool point; = " + out_.per_configuration_meaning[k] + ")";
        out_.per_configuration[k] = coordinate;
      }
    }
    if (rename.empty()) return;
    out_.jacobian = ex_to<matrix>(out_.jacobian.subs(rename));
  }

  // Splits an expanded term into its coefficient and its per-configuration monomial.
  std::pair<ex, ex> split(const ex& term) const {
    ex coefficient = 1, monomial = 1;
    auto per_config = [&](const ex& factor) {
      for (const symbol& s : out_.per_configuration)
        if (factor.has(s)) return true;
      return false;
    };
    if (is_a<GiNaC::mul>(term)) {
      for (std::size_t k = 0; k < term.nops(); ++k) (per_config(term.op(k)) ? monomial : coefficient) *= term.op(k);
    } else {
      (per_config(term) ? monomial : coefficient) *= term;
    }
    return {coefficient, monomial};
  }

  int degree(const ex& monomial) const {
    int d = 0;
    for (const symbol& s : out_.per_configuration) d += monomial.degree(s);
    return d;
  }

  std::string sum_name(const ex& monomial, bool tex) const {
    std::ostringstream s;
    if (tex) {
      s << GiNaC::latex << monomial;
      return "\\sum_i " + s.str();
    }
    s << monomial;
    return "sum(" + s.str() + ")";
  }

  ex sum_of(const ex& monomial) {
    for (const PlanSum& p : out_.sums)
      if ((p.monomial - monomial).is_zero()) return p.symbol;
    out_.sums.push_back({symbol(sum_name(monomial, false), sum_name(monomial, true)), monomial, degree(monomial)});
    return out_.sums.back().symbol;
  }

  void information() {
    out_.sums.push_back({symbol("m", "m"), 1, 0});
    const matrix& J = out_.jacobian;
    const unsigned p = J.cols();
    out_.information = matrix(p, p);
    for (unsigned a = 0; a < p; ++a) {
      for (unsigned b = a; b < p; ++b) {
        ex entry = 0;
        for (unsigned r = 0; r < J.rows(); ++r) entry += J(r, a) * J(r, b);
        entry = canonical(entry);
        ex summed = 0;
        const auto add_term = [&](const ex& term) {
          const auto [coefficient, monomial] = split(term);
          summed += coefficient * sum_of(monomial);
        };
        if (is_a<GiNaC::add>(entry)) {
          for (std::size_t k = 0; k < entry.nops(); ++k) add_term(entry.op(k));
        } else if (!entry.is_zero()) {
          add_term(entry);
        }
        out_.information(a, b) = out_.information(b, a) = summed;
      }
    }
  }

  // sum(u v) = S(u,v) + sum(u) sum(v) / m for every pair of degree-1
  // monomials whose product sum occurs.
  void centre() {
    std::vector<const PlanSum*> first;
    for (const PlanSum& s : out_.sums)
      if (s.degree == 1) first.push_back(&s);
    GiNaC::exmap to_centred;
    const ex m = out_.sums.front().symbol;
    for (std::size_t i = 0; i < first.size(); ++i) {
      for (std::size_t j = i; j < first.size(); ++j) {
        const ex product = first[i]->monomial * first[j]->monomial;
        for (const PlanSum& s : out_.sums) {
          if (s.degree != 2 || !(s.monomial - product).is_zero()) continue;
          std::ostringstream name, tex;
          name << "S(" << first[i]->monomial << "," << first[j]->monomial << ")";
          tex << "S_{" << GiNaC::latex << first[i]->monomial << GiNaC::dflt << "," << GiNaC::latex
              << first[j]->monomial << "}";
          out_.centred.push_back({symbol(name.str(), tex.str()), first[i]->monomial, first[j]->monomial});
          to_centred[s.symbol] = out_.centred.back().symbol + first[i]->symbol * first[j]->symbol / m;
        }
      }
    }
    out_.centred_factored = GiNaC::factor(GiNaC::normal(out_.determinant.subs(to_centred)));
  }

  static bool all_coefficients_positive(const ex& e) {
    const ex x = GiNaC::expand(e);
    if (is_a<GiNaC::add>(x)) {
      for (std::size_t k = 0; k < x.nops(); ++k)
        if (!all_coefficients_positive(x.op(k))) return false;
      return true;
    }
    if (is_a<GiNaC::mul>(x)) {
      for (std::size_t k = 0; k < x.nops(); ++k)
        if (is_a<GiNaC::numeric>(x.op(k)) && ex_to<GiNaC::numeric>(x.op(k)).is_negative()) return false;
      return true;
    }
    return !(is_a<GiNaC::numeric>(x) && ex_to<GiNaC::numeric>(x).is_negative());
  }

  // From the centred, factored determinant F: a sum or cross moment s on
  // which F depends is stationary where dF/ds = 0 within one factor,
  // solved for s; a variance S(u,u) with dF/dS(u,u) a polynomial of
  // positive coefficients (once the stationary values are in) makes F grow.
  void conditions() {
    const ex F = out_.centred_factored;
    GiNaC::exmap stationary;
    std::vector<ex> candidates;
    for (const PlanSum& s : out_.sums)
      if (s.degree == 1) candidates.push_back(s.symbol);
    for (const CentredMoment& c : out_.centred)
      if (!(c.u - c.v).is_zero()) candidates.push_back(c.symbol);
    bool depends_on_centre = false;
    for (const ex& s : candidates) {
      if (!F.has(s)) continue;
      for (const PlanSum& p : out_.sums)
        if (p.degree == 1 && (p.symbol - s).is_zero()) depends_on_centre = true;
      // The factor of F that holds s.
      ex factor = F;
      const ex parts = is_a<GiNaC::mul>(F) ? F : GiNaC::lst{F};
      for (std::size_t k = 0; k < parts.nops(); ++k) {
        ex base = parts.op(k);
        if (is_a<GiNaC::power>(base)) base = base.op(0);
        if (base.has(s)) factor = base;
      }
      const ex d = GiNaC::expand(factor.diff(ex_to<symbol>(s)));
      if (d.degree(s) != 1 || d.ldegree(s) > 1) continue;
      const ex value = GiNaC::normal(-d.coeff(s, 0) / d.coeff(s, 1));
      stationary[s] = value;
      add_condition(s, value, "stationary point of the factor " + to_text(factor) + " (its extremum in " + to_text(s) + ")",
                    "stationary point of $" + to_latex(factor) + "$");
    }
    if (!depends_on_centre && !out_.centred.empty())
      out_.conditions.push_back({OptimalityCondition::Kind::CentreFree, 0, 0,
                                 "the determinant does not depend on where the points' centre lies, only on their spread",
                                 "the determinant does not depend on the centre of the points, only on their spread"});
    for (const CentredMoment& c : out_.centred) {
      if (!(c.u - c.v).is_zero() || !F.has(c.symbol)) continue;
      const ex growth = GiNaC::expand(F.diff(c.symbol).subs(stationary));
      if (growth.is_zero() || !all_coefficients_positive(growth)) continue;
      out_.conditions.push_back(
          {OptimalityCondition::Kind::Grows, c.symbol, 0, "the determinant grows with " + to_text(c.symbol) + ": spread " + to_text(c.u) +
               " as far as its range allows (half of the readings at each end)",
           "$\\partial\\det/\\partial " + to_latex(c.symbol) + " > 0$: spread $" + to_latex(c.u) +
               "$ as far as its range allows"});
    }
  }

  void add_condition(const ex& s, const ex& value, const std::string& why, const std::string& why_tex) {
    out_.conditions.push_back({OptimalityCondition::Kind::Stationary, s, value,
                               to_text(s) + " = " + to_text(value) + "  (" + why + ")",
                               "$" + to_latex(s) + " = " + to_latex(value) + "$ (" + why_tex + ")"});
  }

  static std::string to_text(const ex& e) {
    std::ostringstream s;
    s << e;
    return s.str();
  }
  static std::string to_latex(const ex& e) {
    std::ostringstream s;
    s << GiNaC::latex << e;
    return s.str();
  }

  const Model& model_;
  const InformationOptions& options_;
  DerivedInformation out_;
  std::vector<symbol> eps_;
  std::vector<std::pair<symbol, symbol>> trig_;
  std::vector<std::optional<symbol>> joint_value_;
  std::map<std::size_t, std::size_t> length_of_;
  matrix tool_position_;
};

}  // namespace

DerivedInformation derive_information(const Model& model, const InformationOptions& options) {
  return Deriver(model, options).run();
}

double evaluate_at_plan(const DerivedInformation& d, const GiNaC::ex& e, const std::vector<std::vector<double>>& values) {
  GiNaC::exmap numbers;
  for (std::size_t k = 0; k < d.lengths.size(); ++k) numbers[d.lengths[k]] = d.length_values[k];
  GiNaC::exmap sums;
  for (const PlanSum& s : d.sums) {
    double total = 0;
    for (const std::vector<double>& config : values) {
      GiNaC::exmap at;
      for (std::size_t k = 0; k < d.per_configuration.size(); ++k) at[d.per_configuration[k]] = config[k];
      total += GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(s.monomial.subs(at))).to_double();
    }
    sums[s.symbol] = total;
  }
  for (const CentredMoment& c : d.centred) {
    double uv = 0, u = 0, v = 0;
    for (const std::vector<double>& config : values) {
      GiNaC::exmap at;
      for (std::size_t k = 0; k < d.per_configuration.size(); ++k) at[d.per_configuration[k]] = config[k];
      const double a = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c.u.subs(at))).to_double();
      const double b = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c.v.subs(at))).to_double();
      uv += a * b;
      u += a;
      v += b;
    }
    sums[c.symbol] = uv - u * v / static_cast<double>(values.size());
  }
  const GiNaC::ex value = GiNaC::evalf(e.subs(sums).subs(numbers));
  KINSYNTH_ASSERT_INVARIANT(GiNaC::is_a<GiNaC::numeric>(value), "evaluate_at_plan: the expression has free symbols left");
  return GiNaC::ex_to<GiNaC::numeric>(value).to_double();
}

}  // namespace kinsynth::symbolic
