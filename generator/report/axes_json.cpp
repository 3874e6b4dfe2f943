#include "report/axes_json.hpp"

#include <algorithm>
#include <cmath>

#include "io/printer.hpp"
#include "model/notation.hpp"
#include "report/json_writer.hpp"

namespace kinsynth {
namespace {

void vector(JsonWriter& j, const char* name, const Eigen::Vector3d& v) {
  j.key(name).value(std::span<const double>(v.data(), 3));
}

Eigen::Vector3d direction(const IdentifiedAxis& a) { return a.frame.linear().col(2); }

}  // namespace

std::string axes_json(const std::string& data_file, const Model& model, const AxisExperiment& e) {
  JsonWriter j;
  j.begin_object();
  j.key("data").value(data_file);
  j.key("rest").value(std::span<const double>(e.rest.data(), static_cast<std::size_t>(e.rest.size())));
  j.key("axes").begin_array();
  for (std::size_t k = 0; k < e.axes.size(); ++k) {
    const IdentifiedAxis& a = e.axes[k];
    const bool revolute = model.joints[k].type == JointType::Revolute;
    j.begin_object();
    j.key("joint").value(model.joints[k].variable);
    j.key("type").value(revolute ? "revolute" : "prismatic");
    vector(j, "point", a.frame.translation());
    vector(j, "direction", direction(a));
    j.key("rms_residual").value(a.rms_residual);
    if (revolute) j.key("radius").value(a.radius);
    j.end_object();
  }
  j.end_array();
  j.key("angles").begin_array();
  for (std::size_t k = 1; k < e.axes.size(); ++k) {
    const double c = direction(e.axes[k - 1]).dot(direction(e.axes[k]));
    j.begin_object();
    j.key("first").value(model.joints[k - 1].variable);
    j.key("second").value(model.joints[k].variable);
    j.key("angle").value(std::acos(std::clamp(c, -1.0, 1.0)));
    j.end_object();
  }
  j.end_array();
  j.key("chain").value(format_chain(e.model));
  j.key("model").value(print_model(e.model));
  j.end_object();
  return j.str();
}

}  // namespace kinsynth
