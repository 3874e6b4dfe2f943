#include "io/urdf_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include "kinematics/block_decomposition.hpp"
#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"
#include "parse/utf8.hpp"

namespace kinsynth {
namespace {

// urdfdom reports why it rejects a file through console_bridge; collect those
// lines for the error message instead of letting them go to stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) lines.push_back(text);
  }
  std::vector<std::string> lines;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const std::string& source) {
  // Checked before urdfdom sees it: TinyXML reads past the end of a text
  // that stops inside a multi-byte character, and a NUL would end the
  // document early without a word.
  if (const auto problem = utf8_problem(xml))
    throw UrdfError(source + ":" + std::to_string(problem->line) + ":" + std::to_string(problem->column) +
                    ": not a valid URDF: " + problem->message);
  static std::mutex console_mutex;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(console_mutex);
  CollectingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string exception;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    exception = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (model) return model;
  std::string why;
  for (const std::string& l : handler.lines) why += (why.empty() ? "" : "; ") + l;
  if (!exception.empty()) why += (why.empty() ? "" : "; ") + exception;
  throw UrdfError(source + ": not a valid URDF: " + (why.empty() ? std::string("urdfdom gave no reason") : why));
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

UrdfJoint convert_joint(const urdf::Joint& j, const std::string& source) {
  UrdfJoint out;
  out.name = j.name;
  out.parent_link = j.parent_link_name;
  out.child_link = j.child_link_name;
  out.origin = to_isometry(j.parent_to_joint_origin_transform);
  if (j.mimic)
    throw UrdfError(fmt::format("{}: joint '{}' mimics joint '{}': a mimic joint is not an independent joint and "
                                "cannot be modelled; choose a chain without it (--base/--tip)",
                                source, j.name, j.mimic->joint_name));
  switch (j.type) {
    case urdf::Joint::FIXED: out.type = UrdfJoint::Type::Fixed; return out;
    case urdf::Joint::REVOLUTE: out.type = UrdfJoint::Type::Revolute; break;
    case urdf::Joint::CONTINUOUS: out.type = UrdfJoint::Type::Continuous; break;
    case urdf::Joint::PRISMATIC: out.type = UrdfJoint::Type::Prismatic; break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
      throw UrdfError(fmt::format("{}: joint '{}' is {}: only revolute, continuous, prismatic and fixed joints are "
                                  "modelled (a {} joint is several motions, not one)",
                                  source, j.name, j.type == urdf::Joint::FLOATING ? "floating" : "planar",
                                  j.type == urdf::Joint::FLOATING ? "floating" : "planar"));
    default:
      throw UrdfError(fmt::format("{}: joint '{}' has an unknown type", source, j.name));
  }
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!axis.allFinite())
    throw UrdfError(fmt::format("{}: joint '{}' has an axis that is not finite: {} {} {}", source, j.name, axis.x(),
                                axis.y(), axis.z()));
  // stableNorm: the plain norm squares the components, so an axis such as
  // "1e308 0 1" would get an infinite length and normalise to zero.
  const double length = axis.stableNorm();
  if (!(length > 1e-9)) throw UrdfError(fmt::format("{}: joint '{}' has a zero axis", source, j.name));
  out.axis = axis / length;
  if (out.type == UrdfJoint::Type::Continuous) {
    out.lower = -default_revolute_limit;
    out.upper = default_revolute_limit;
  } else {
    if (!j.limits) throw UrdfError(fmt::format("{}: joint '{}' has no <limit>", source, j.name));
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
    if (!(out.lower < out.upper))
      throw UrdfError(fmt::format("{}: joint '{}' has limits lower {} >= upper {}", source, j.name, out.lower,
                                  out.upper));
  }
  return out;
}

std::string link_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + ("'" + n + "'");
  return s;
}

// The joint's motion written about a coordinate axis: A R_e(q) A^-1.
struct AxisForm {
  Elementary motion;
  Eigen::Isometry3d alignment = Eigen::Isometry3d::Identity();  // A
};

AxisForm axis_form(const UrdfJoint& joint) {
  const Motion m = joint.type == UrdfJoint::Type::Prismatic ? Motion::Translation : Motion::Rotation;
  constexpr double exact = 1e-12;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    if ((joint.axis - e).norm() < exact) return {{m, static_cast<Axis>(k)}, Eigen::Isometry3d::Identity()};
    if ((joint.axis + e).norm() < exact) {
      // Half a turn about another coordinate axis turns e into -e.
      const Eigen::Vector3d flip = k == 2 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
      Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
      a.linear() = Eigen::AngleAxisd(std::numbers::pi, flip).toRotationMatrix();
      return {{m, static_cast<Axis>(k)}, a};
    }
  }
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis).toRotationMatrix();
  return {{m, Axis::Z}, a};
}

}  // namespace

bool is_urdf_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".urdf";
}

UrdfChain read_urdf_chain(const std::string& path, const UrdfChainOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UrdfError(path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_urdf_chain(text.str(), path, options);
}

UrdfChain parse_urdf_chain(const std::string& xml, const std::string& source, const UrdfChainOptions& options) {
  const urdf::ModelInterfaceSharedPtr urdf = parse_with_urdfdom(xml, source);
  UrdfChain chain;
  chain.source = source;
  chain.robot = urdf->getName();
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw UrdfError(source + ": the URDF has no root link");

  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  std::vector<std::string> all_names, leaves;
  for (const auto& l : links) {
    all_names.push_back(l->name);
    if (l->child_links.empty()) leaves.push_back(l->name);
  }
  std::sort(leaves.begin(), leaves.end());
  std::sort(all_names.begin(), all_names.end());

  chain.base = options.base.empty() ? root->name : options.base;
  if (options.tip.empty()) {
    if (leaves.size() != 1)
      throw UrdfError(fmt::format("{}: the URDF has {} leaf links ({}); choose the chain's end with --tip LINK", source,
                                  leaves.size(), link_list(leaves)));
    chain.tip = leaves.front();
  } else {
    chain.tip = options.tip;
  }
  for (const std::string* name : {&chain.base, &chain.tip})
    if (!urdf->getLink(*name))
      throw UrdfError(fmt::format("{}: no link '{}' in the URDF (links: {})", source, *name, link_list(all_names)));

  // Walk from the tip towards the root until the base is met. urdfdom lets
  // a joint name one link as its parent and its child; the walk would then
  // go round that link for ever, so a link met twice is refused.
  std::vector<UrdfJoint> reversed;
  std::set<std::string> walked;
  urdf::LinkConstSharedPtr link = urdf->getLink(chain.tip);
  while (link->name != chain.base) {
    if (!walked.insert(link->name).second)
      throw UrdfError(fmt::format("{}: joint '{}' closes a loop: link '{}' is its own ancestor, and a serial chain "
                                  "has no loop",
                                  source, link->parent_joint ? link->parent_joint->name : std::string("?"),
                                  link->name));
    if (!link->parent_joint)
      throw UrdfError(fmt::format("{}: link '{}' is not on the way from the root to link '{}', so there is no chain "
                                  "from '{}' to '{}'",
                                  source, chain.base, chain.tip, chain.base, chain.tip));
    reversed.push_back(convert_joint(*link->parent_joint, source));
    link = urdf->getLink(link->parent_joint->parent_link_name);
  }
  chain.joints.assign(reversed.rbegin(), reversed.rend());
  return chain;
}

Eigen::Isometry3d joint_alignment(const UrdfJoint& joint) { return axis_form(joint).alignment.inverse(); }

Eigen::Isometry3d joint_transform(const UrdfJoint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == UrdfJoint::Type::Prismatic)
    motion.translation() = q * joint.axis;
  else if (joint.moves())
    motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  return joint.origin * motion;
}

Model model_from_urdf_chain(const UrdfChain& chain) {
  ModelBuilder b(chain.robot);
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (const UrdfJoint& joint : chain.joints) {
    pending = pending * joint.origin;
    if (!joint.moves()) continue;
    const AxisForm form = axis_form(joint);
    append_constant_transform(b, pending * form.alignment);
    try {
      const std::size_t j = b.add_joint(form.motion, joint.name);
      b.set_limits(j, joint.lower, joint.upper);
    } catch (const ModelError& e) {
      throw UrdfError(chain.source + ": joint '" + joint.name + "': " + e.what());
    }
    pending = form.alignment.inverse();
  }
  append_constant_transform(b, pending);
  if (b.peek().joints.empty())
    throw UrdfError(fmt::format("{}: the chain from '{}' to '{}' has no moving joint", chain.source, chain.base,
                                chain.tip));
  return std::move(b).build();
}

}  // namespace kinsynth
