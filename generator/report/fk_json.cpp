#include "report/fk_json.hpp"

#include "kinsynth/runtime/so3.hpp"
#include "report/describe.hpp"
#include "report/json_writer.hpp"

namespace kinsynth {
namespace {

void vector(JsonWriter& j, const char* name, const Eigen::Vector3d& v) {
  j.key(name).value(std::span<const double>(v.data(), 3));
}

}  // namespace

std::string fk_json(const Model& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& end) {
  JsonWriter j;
  j.begin_object();
  j.key("model").value(model.name);
  j.key("joints").begin_array();
  for (const Joint& joint : model.joints) j.value(joint.variable);
  j.end_array();
  j.key("q").value(std::span<const double>(q.data(), static_cast<std::size_t>(q.size())));
  j.key("transform").begin_array();
  for (int r = 0; r < 4; ++r) {
    j.begin_array();
    for (int c = 0; c < 4; ++c) j.value(end.matrix()(r, c));
    j.end_array();
  }
  j.end_array();
  vector(j, "position", end.translation());
  vector(j, "rotation_vector", runtime::so3::log(end.linear()));
  vector(j, "rpy", roll_pitch_yaw(end.linear()));
  if (model.tool_point) vector(j, "tool_point", end * *model.tool_point);
  j.end_object();
  return j.str();
}

}  // namespace kinsynth
