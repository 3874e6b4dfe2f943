#include "report/synthesis_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "report/json_writer.hpp"
#include "report/describe.hpp"
#include "io/printer.hpp"
#include "model/notation.hpp"

namespace kinsynth {
namespace {

std::string gap_text(double gap) { return std::isinf(gap) ? "full rank" : fmt::format("gap {:.2e}", gap); }

std::string free_parameter_names(const Model& m) {
  std::string out;
  for (std::size_t i : m.free_parameters()) out += (out.empty() ? "" : " ") + m.parameters[i].name;
  return out;
}

std::string method_text(const SynthesisResult& r, const SynthesisOptions& o) {
  if (r.method_used == SynthesisMethod::Columns && !r.fallback_reason.empty())
    return "columns, strategy " + r.strategy_applied + " (the rules did not apply; see below)";
  if (r.method_used == SynthesisMethod::Columns)
    return o.strategy == r.strategy_applied ? "columns, strategy " + o.strategy
                                            : "columns, strategy " + o.strategy + " (applied as " + r.strategy_applied + ")";
  return r.numerically_completed > 0
             ? fmt::format("rules ({} middle terms found numerically)", r.numerically_completed)
             : std::string("rules");
}

std::string json_string(std::string_view s) { return JsonWriter::quote(s); }

std::string json_number(double v) { return std::isfinite(v) ? format_number(v) : "null"; }

}  // namespace

std::string proof_line(const RankProof& p) {
  std::string frame = p.measuring_frame_rank > 0
                          ? fmt::format(" (ranks net of the measuring frame's {} columns)", p.measuring_frame_rank)
                          : "";
  return fmt::format("{} parameters = rank {} of the reduced model ({}) = rank {} of the complete model ({}){}: {}",
                     p.parameters, p.own_rank, gap_text(p.own_gap), p.complete_rank, gap_text(p.complete_gap),
                     frame, p.holds() ? "complete and irreducible" : "NOT complete and irreducible");
}

std::string synthesis_text_report(const SynthesisResult& r, const MeasurementSpec& measurement,
                                  const SynthesisOptions& options) {
  std::string out;
  out += fmt::format("# synthesis of {} for {} measurements, method {}\n", r.reduced.name,
                     measurement_name(measurement.kind), method_text(r, options));
  if (!r.fallback_reason.empty())
    out += "# the rules method gave way to the columns method: " + r.fallback_reason + "\n";
  if (!r.tool_point_note.empty()) out += "# " + r.tool_point_note + "\n";
  out += fmt::format("# complete model (eq. 5, {} parameters): T = {}\n", r.complete.parameter_count(),
                     format_chain(r.complete));
  out += fmt::format("# reduced model: T = {}\n", format_chain(r.reduced));
  out += fmt::format("# parameters ({}): {}\n", r.reduced.free_parameters().size(), free_parameter_names(r.reduced));
  out += fmt::format("# eliminated ({}):\n", r.eliminated.size());
  for (const EliminatedParameter& e : r.eliminated) {
    const std::string action =
        e.fixed_at_nominal ? "fixed at " + format_value(e.nominal, e.dimension) : std::string("removed");
    out += fmt::format("#   {:<6} {:<10} {}: {}\n", e.name, role_name(e.role), action, e.reason);
  }
  out += fmt::format("# column selection: smallest kept residual {:.2e}, largest rejected {:.2e} (tolerance 1e-8)\n",
                     r.smallest_kept_residual, r.largest_rejected_residual);
  out += "# proof: " + proof_line(r.proof) + "\n";
  out += print_model(r.reduced);
  return out;
}

std::string synthesis_json_report(const SynthesisResult& r, const MeasurementSpec& measurement,
                                  const SynthesisOptions& /*options: the result says what was applied*/) {
  std::string out = "{\n";
  out += fmt::format("  \"robot\": {},\n", json_string(r.reduced.name));
  out += fmt::format("  \"measurement\": {},\n", json_string(measurement_name(measurement.kind)));
  out += fmt::format("  \"method\": {},\n", json_string(method_name(r.method_used)));
  out += fmt::format("  \"fallback_reason\": {},\n",
                     r.fallback_reason.empty() ? std::string("null") : json_string(r.fallback_reason));
  out += fmt::format("  \"strategy\": {},\n",
                     r.method_used == SynthesisMethod::Columns ? json_string(r.strategy_applied) : "null");
  out += fmt::format("  \"numerically_completed\": {},\n", r.numerically_completed);
  out += fmt::format("  \"smallest_kept_residual\": {},\n", json_number(r.smallest_kept_residual));
  out += fmt::format("  \"largest_rejected_residual\": {},\n", json_number(r.largest_rejected_residual));
  out += fmt::format("  \"complete_chain\": {},\n", json_string(format_chain(r.complete)));
  out += fmt::format("  \"chain\": {},\n", json_string(format_chain(r.reduced)));
  out += fmt::format("  \"model\": {},\n", json_string(print_model(r.reduced)));
  out += "  \"parameters\": [";
  bool first = true;
  for (std::size_t i : r.reduced.free_parameters()) {
    out += (first ? "" : ", ") + json_string(r.reduced.parameters[i].name);
    first = false;
  }
  out += "],\n  \"eliminated\": [\n";
  for (std::size_t k = 0; k < r.eliminated.size(); ++k) {
    const EliminatedParameter& e = r.eliminated[k];
    out += fmt::format("    {{\"name\": {}, \"role\": {}, \"nominal\": {}, \"action\": {}, \"reason\": {}}}{}\n",
                       json_string(e.name), json_string(role_name(e.role)), json_number(e.nominal),
                       json_string(e.fixed_at_nominal ? "fixed" : "removed"), json_string(e.reason),
                       k + 1 < r.eliminated.size() ? "," : "");
  }
  const RankProof& p = r.proof;
  out += "  ],\n";
  out += fmt::format(
      "  \"proof\": {{\"parameters\": {}, \"own_rank\": {}, \"complete_rank\": {}, \"measuring_frame_rank\": {}, "
      "\"own_gap\": {}, \"complete_gap\": {}, \"holds\": {}}}\n",
      p.parameters, p.own_rank, p.complete_rank, p.measuring_frame_rank, json_number(p.own_gap),
      json_number(p.complete_gap), p.holds() ? "true" : "false");
  out += "}\n";
  return out;
}

}  // namespace kinsynth
