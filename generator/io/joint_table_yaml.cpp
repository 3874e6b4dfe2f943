// The YAML joint table read back with yaml-cpp.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "model/model_error.hpp"
#include "io/joint_table.hpp"

namespace kinsynth {
namespace {

class TableReader {
 public:
  explicit TableReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark m = at.Mark();
    if (m.line < 0) throw ModelError(source_ + ": " + what);
    throw ModelError(fmt::format("{}:{}:{}: {}", source_, m.line + 1, m.column + 1, what));
  }

  YAML::Node member(const YAML::Node& map, const char* key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, fmt::format("missing '{}'", key));
    return n;
  }

  double number(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": expected a number");
    }
  }

  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, what + ": expected three numbers [x, y, z]");
    return {number(n[0], what), number(n[1], what), number(n[2], what)};
  }

  Eigen::Isometry3d origin(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, what + ": expected {xyz: [..], rpy: [..]}");
    const Eigen::Vector3d xyz = vector3(member(n, "xyz"), what + " xyz");
    const Eigen::Vector3d rpy = vector3(member(n, "rpy"), what + " rpy");
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = xyz;
    t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return t;
  }

  Axis axis(const YAML::Node& n, const std::string& what) const {
    const Eigen::Vector3d v = vector3(n, what);
    for (int k = 0; k < 3; ++k)
      if (v == Eigen::Vector3d::Unit(k)) return static_cast<Axis>(k);
    fail(n, what + ": expected [1, 0, 0], [0, 1, 0] or [0, 0, 1]");
  }

  JointTable table(const YAML::Node& root) const {
    if (!root.IsMap()) fail(root, "expected a joint table (robot, joints, tool)");
    JointTable t;
    if (root["robot"]) t.robot = root["robot"].as<std::string>();
    const YAML::Node joints = member(root, "joints");
    if (!joints.IsSequence()) fail(joints, "joints: expected a list");
    for (const YAML::Node& j : joints) {
      JointTableRow row;
      row.name = member(j, "name").as<std::string>();
      const std::string type = member(j, "type").as<std::string>();
      if (type != "revolute" && type != "prismatic")
        fail(j["type"], "joint '" + row.name + "': type '" + type + "' is neither revolute nor prismatic");
      row.type = type == "revolute" ? JointType::Revolute : JointType::Prismatic;
      row.origin = origin(member(j, "origin"), "joint '" + row.name + "' origin");
      row.axis = axis(member(j, "axis"), "joint '" + row.name + "' axis");
      row.offset = j["offset"] ? number(j["offset"], "joint '" + row.name + "' offset") : 0.0;
      const YAML::Node limits = member(j, "limits");
      if (!limits.IsSequence() || limits.size() != 2) fail(limits, "joint '" + row.name + "' limits: expected [lower, upper]");
      row.lower = number(limits[0], "limits");
      row.upper = number(limits[1], "limits");
      if (!(row.lower < row.upper)) fail(limits, "joint '" + row.name + "' limits: lower is not below upper");
      t.joints.push_back(row);
    }
    t.tool = origin(member(root, "tool"), "tool");
    if (root["tool_point"]) t.tool_point = vector3(root["tool_point"], "tool_point");
    return t;
  }

 private:
  std::string source_;
};

}  // namespace

bool is_yaml_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".yaml" || ext == ".yml";
}

Model parse_joint_table_yaml(const std::string& text, const std::string& source) {
  TableReader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(fmt::format("{}:{}:{}: {}", source, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  try {
    return model_from_joint_table(reader.table(root));
  } catch (const YAML::Exception& e) {
    throw ModelError(fmt::format("{}:{}:{}: {}", source, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

Model load_joint_table_yaml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_joint_table_yaml(s.str(), path);
}

}  // namespace kinsynth
