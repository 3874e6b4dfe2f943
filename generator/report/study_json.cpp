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
  j.members({{"study", "fig1"}, {"runs", o.runs}, {"seed", static_cast<long>(o.seed)}, {"sigma", o.sigma},
             {"radius", o.radius}});
  pair(j, "range", o.revolute_lower, o.revolute_upper);
  pair(j, "stroke", o.prismatic_lower, o.prismatic_upper);
  j.key("rows").begin_array();
  for (const AxisStudyRow& r : rows)
    j.object({{"n", r.n}, {"revolute_known", r.revolute_known}, {"revolute_proposed", r.revolute_proposed},
              {"revolute_known_sim", r.revolute_known_sim}, {"revolute_proposed_sim", r.revolute_proposed_sim},
              {"prismatic_known", r.prismatic_known}, {"prismatic_proposed", r.prismatic_proposed},
              {"prismatic_known_sim", r.prismatic_known_sim}, {"prismatic_proposed_sim", r.prismatic_proposed_sim}});
  j.end_array();
  j.end_object();
  return j.str();
}

std::string scara_study_json(const ScaraStudyOptions& o, const ScaraStudy& s) {
  JsonWriter j;
  j.begin_object();
  j.members({{"study", "fig2"}, {"runs", o.runs}, {"seed", static_cast<long>(o.seed)}, {"sigma", o.sigma}});
  j.key("offset").begin_array().value(o.offset.x()).value(o.offset.y()).value(o.offset.z()).end_array();
  j.key("parameters").begin_array();
  for (std::size_t c = 0; c < s.names.size(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    j.object({{"name", s.names[c]}, {"robot", static_cast<bool>(s.robot_parameter[c])},
              {"predicted_known", s.predicted_known[i]}, {"predicted_proposed", s.predicted_proposed[i]},
              {"rms_known", s.rms_known[i]}, {"rms_proposed", s.rms_proposed[i]},
              {"rms_known_offset", s.rms_known_offset[i]}, {"rms_proposed_offset", s.rms_proposed_offset[i]}});
  }
  j.end_array();
  j.key("largest_robot_change").value(s.largest_robot_change);
  j.key("base_change").begin_array().value(s.base_change.x()).value(s.base_change.y()).end_array();
  j.end_object();
  return j.str();
}

}  // namespace kinsynth
