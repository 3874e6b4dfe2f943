// The information matrix J_a^T J_a of a model measured at m configurations,
// and its determinant, in closed form (paper 6.2, eq. 30 and 31).
//
// J_a^T J_a = sum_i J(q_i)^T J(q_i). Each entry of J(q)^T J(q) is, after
// sin^2 = 1 - cos^2, a polynomial in the per-configuration quantities: the
// cosine and sine of every revolute joint and the value of every prismatic
// one (or the tool-point coordinate it equals). Summing over the m
// configurations turns each monomial into one symbol, its sum over the
// plan, so J_a^T J_a and its determinant become expressions in finitely
// many sums whatever m is. Nominal lengths stay symbols named after their
// parameters; the derivative is taken at the nominal values.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/model.hpp"

namespace kinsynth::symbolic {

struct InformationOptions {
  bool orientation_rows = false;  // pose measured (3 + 3 rows), else position only
  // The paper's normalisation: a length parameter with non-zero nominal L
  // is estimated as a relative error dL / L, so its column is scaled by L
  // and lengths enter like angles.
  bool normalise_lengths = false;
  std::size_t max_parameters = 10;  // the determinant's size grows fast
};

// A sum over the plan of one per-configuration monomial.
struct PlanSum {
  GiNaC::symbol symbol;  // printed as e.g. "sum(x*y)" or "m"
  GiNaC::ex monomial;    // in the per-configuration symbols; 1 for m
  int degree = 0;        // total degree in the per-configuration symbols
};

// A centred second moment S_uv = sum(u v) - sum(u) sum(v) / m.
struct CentredMoment {
  GiNaC::symbol symbol;  // "S(x,y)"
  GiNaC::ex u, v;        // degree-1 monomials
};

// A condition for the determinant's maximum found from its factored form.
struct OptimalityCondition {
  enum class Kind { Stationary, Grows, CentreFree } kind = Kind::Stationary;
  GiNaC::ex quantity;  // the sum or moment concerned (none for CentreFree)
  GiNaC::ex value;     // Stationary: where the determinant is stationary in it
  std::string text;
  std::string latex;
};

struct DerivedInformation {
  std::vector<std::string> parameters;      // columns: the model's non-fixed parameters
  std::vector<GiNaC::symbol> per_configuration;  // c_q1, s_q1, x, ...
  std::vector<std::string> per_configuration_meaning;  // "cos(q1)", "x = q1 (tool point)", ...
  std::vector<GiNaC::symbol> lengths;        // nominal lengths kept symbolic
  std::vector<double> length_values;         // their nominal values
  GiNaC::matrix jacobian;                    // J(q) at nominal, rows x parameters
  std::vector<PlanSum> sums;                 // m first
  GiNaC::matrix information;                 // J_a^T J_a in the sums
  GiNaC::ex determinant;                     // expanded
  GiNaC::ex factored;                        // GiNaC::factor of it
  std::vector<CentredMoment> centred;        // used by centred_factored
  GiNaC::ex centred_factored;                // in centred moments, factored
  std::vector<OptimalityCondition> conditions;
};

// Throws InputError for a model with more than max_parameters
// non-fixed parameters, or a non-zero nominal angle that is not a multiple
// of 90 degrees (its sine and cosine would be inexact).
DerivedInformation derive_information(const Model& model, const InformationOptions& options);

// Substitutes numbers for the sums (computed from per-configuration values)
// and lengths: the numeric value of an expression of DerivedInformation at
// a plan. `values` are per configuration, in per_configuration order.
double evaluate_at_plan(const DerivedInformation& d, const GiNaC::ex& e,
                        const std::vector<std::vector<double>>& values);

}  // namespace kinsynth::symbolic
