#include "report/plan_json.hpp"

#include "report/json_writer.hpp"

namespace kinsynth {
namespace {

void quality(JsonWriter& j, const std::string& name, const PlanQuality& q) {
  j.begin_object();
  j.key("name").value(name);
  j.key("poses").value(static_cast<long>(q.configurations));
  j.key("criterion").value(q.criterion);
  j.key("rank").value(q.rank.rank);
  j.key("columns").value(static_cast<long>(q.column_names.size()));
  j.key("identifiable").value(q.identifiable);
  j.key("condition_number").value(q.condition);  // null when rank-deficient (inf)
  j.key("singular_values").begin_array();
  for (Eigen::Index k = 0; k < q.rank.singular_values.size(); ++k) j.value(q.rank.singular_values[k]);
  j.end_array();
  j.key("rank_threshold").value(q.rank.threshold);
  j.key("sigma").begin_array();
  for (Eigen::Index k = 0; k < q.sigma.size(); ++k) j.value(q.sigma[k]);
  j.end_array();
  j.end_object();
}

}  // namespace

std::string plan_json(const PlanDocument& d) {
  JsonWriter j;
  j.begin_object();
  j.key("model").value(d.model->name);
  j.key("measurement").value(d.measurement);
  j.key("criterion").value(d.criterion);
  j.key("sigma").value(d.sigma);
  j.key("candidates").value(d.candidates);
  const PlanQuality& first = *d.plans.front().second;
  j.key("parameters").begin_array();
  for (std::size_t c = 0; c < first.column_names.size(); ++c) {
    j.begin_object();
    j.key("name").value(first.column_names[c]);
    j.key("unit").value(first.column_is_length[c] ? "m" : "rad");
    j.end_object();
  }
  j.end_array();
  const PoseSelection& s = *d.selection;
  j.key("selection").begin_object();
  j.key("greedy_value").value(s.greedy_value);
  j.key("value").value(s.value);
  j.key("sweeps").value(static_cast<long>(s.sweeps));
  j.key("exchanges").value(static_cast<long>(s.exchanges));
  j.key("converged").value(s.converged);
  j.end_object();
  j.key("plans").begin_array();
  for (const auto& [name, q] : d.plans) quality(j, name, *q);
  j.end_array();
  j.key("joints").begin_array();
  for (const Joint& joint : d.model->joints) j.value(joint.variable);
  j.end_array();
  j.key("configurations").begin_array();
  for (Eigen::Index i = 0; i < d.configurations->cols(); ++i) {
    j.begin_array();
    for (Eigen::Index k = 0; k < d.configurations->rows(); ++k) j.value((*d.configurations)(k, i));
    j.end_array();
  }
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

}  // namespace kinsynth
