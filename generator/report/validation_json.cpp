#include "report/validation_json.hpp"

namespace kinsynth {
namespace {

// worst_pose: the worst pose's number in the file (a held-out subset keeps
// the file's numbers).
void statistics(JsonWriter& j, const char* name, const ErrorStatistics& e, const std::vector<long>& pose_numbers) {
  j.key(name).begin_object();
  j.key("mean").value(e.mean);
  j.key("rms").value(e.rms);
  j.key("max").value(e.max);
  const auto worst = static_cast<std::size_t>(e.worst);
  j.key("worst_pose").value(e.worst >= 0 && worst < pose_numbers.size() ? pose_numbers[worst] : e.worst + 1);
  j.end_object();
}

void errors(JsonWriter& j, const char* name, const std::vector<double>& e) {
  j.key(name).begin_array();
  for (double v : e) j.value(v);
  j.end_array();
}

void members(JsonWriter& j, const ModelValidation& v, bool per_pose) {
  statistics(j, "position", v.position, v.pose_numbers);
  if (v.has_orientation) statistics(j, "orientation", v.orientation, v.pose_numbers);
  if (per_pose) {
    errors(j, "position_errors", v.position_error);
    if (v.has_orientation) errors(j, "orientation_errors", v.orientation_error);
  }
  if (v.placement) {
    j.key("placement").begin_array();
    for (double x : *v.placement) j.value(x);
    j.end_array();
  }
}

}  // namespace

void write_validation(JsonWriter& j, const char* name, const ModelValidation& v, bool per_pose) {
  j.key(name).begin_object();
  members(j, v, per_pose);
  j.end_object();
}

std::string validation_json(const std::string& data_file,
                            const std::vector<std::pair<std::string, ModelValidation>>& models) {
  JsonWriter j;
  j.begin_object();
  j.key("data").value(data_file);
  j.key("poses").value(models.empty() ? 0L : models.front().second.poses);
  j.key("models").begin_array();
  for (const auto& [name, v] : models) {
    j.begin_object();
    j.key("name").value(name);
    members(j, v, true);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace kinsynth
