#include "report/study_json.hpp"

#include "report/json_writer.hpp"

namespace kinsynth {
namespace {

void pair(JsonWriter& j, const char* name, double lower, double upper) {
  j.key(name).begin_array().value(lower).value(upper).end_array();
}

}  // namespace

std::string axis_study_json(const AxisStudyOptions& o, const std::vector<AxisStudyRow>& rows) {
  JsonWriter j;
  j.begin_object();
  j.key("study").value("fig1");
  j.key("runs").value(o.runs);
  j.key("seed").value(static_cast<long>(o.seed));
  j.key("sigma").value(o.sigma);
  j.key("radius").value(o.radius);
  pair(j, "range", o.revolute_lower, o.revolute_upper);
  pair(j, "stroke", o.prismatic_lower, o.prismatic_upper);
  j.key("rows").begin_array();
  for (const AxisStudyRow& r : rows) {
    j.begin_object();
    j.key("n").value(r.n);
    j.key("revolute_known").value(r.revolute_known);
    j.key("revolute_proposed").value(r.revolute_proposed);
    j.key("revolute_known_sim").value(r.revolute_known_sim);
    j.key("revolute_proposed_sim").value(r.revolute_proposed_sim);
    j.key("prismatic_known").value(r.prismatic_known);
    j.key("prismatic_proposed").value(r.prismatic_proposed);
    j.key("prismatic_known_sim").value(r.prismatic_known_sim);
    j.key("prismatic_proposed_sim").value(r.prismatic_proposed_sim);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

std::string scara_study_json(const ScaraStudyOptions& o, const ScaraStudy& s) {
  JsonWriter j;
  j.begin_object();
  j.key("study").value("fig2");
  j.key("runs").value(o.runs);
  j.key("seed").value(static_cast<long>(o.seed));
  j.key("sigma").value(o.sigma);
  j.key("offset").begin_array().value(o.offset.x()).value(o.offset.y()).value(o.offset.z()).end_array();
  j.key("parameters").begin_array();
  for (std::size_t c = 0; c < s.names.size(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    j.begin_object();
    j.key("name").value(s.names[c]);
    j.key("robot").value(static_cast<bool>(s.robot_parameter[c]));
    j.key("predicted_known").value(s.predicted_known[i]);
    j.key("predicted_proposed").value(s.predicted_proposed[i]);
    j.key("rms_known").value(s.rms_known[i]);
    j.key("rms_proposed").value(s.rms_proposed[i]);
    j.key("rms_known_offset").value(s.rms_known_offset[i]);
    j.key("rms_proposed_offset").value(s.rms_proposed_offset[i]);
    j.end_object();
  }
  j.end_array();
  j.key("largest_robot_change").value(s.largest_robot_change);
  j.key("base_change").begin_array().value(s.base_change.x()).value(s.base_change.y()).end_array();
  j.end_object();
  return j.str();
}

}  // namespace kinsynth
