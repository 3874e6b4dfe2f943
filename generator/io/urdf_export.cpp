#include "io/urdf_export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <tinyxml.h>

#include "kinematics/block_decomposition.hpp"
#include "kinematics/forward.hpp"
#include "model/notation.hpp"
#include "io/joint_table.hpp"

namespace kinsynth {
namespace {

// Origins, axes and angles computed from the model's transforms, without
// their last ulps of rounding (tidy_computed): "0.333", not
// "0.33299999999999996".
std::string format_xyz(const Eigen::Vector3d& v) {
  return format_number(tidy_computed(v.x())) + " " + format_number(tidy_computed(v.y())) + " " +
         format_number(tidy_computed(v.z()));
}

// The whitespace-separated numbers of an attribute, as written.
std::vector<std::string> attribute_words(const TiXmlElement* element, const char* name) {
  std::vector<std::string> words;
  const char* text = element ? element->Attribute(name) : nullptr;
  if (!text) return words;
  std::istringstream in(text);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// What the calibration leaves in place is written as the original wrote it.
// A position-only rig does not see the flange's orientation, and many origins
// keep their x or y; recomposed, those carry rounding (0.1200000000000001),
// and an orientation with a pitch beyond 90 deg (rpy="0 1.5708 0") comes back
// from the matrix by another triple of angles. A coordinate of the origin,
// or the whole rotation, that the new transform gives to 1e-12 (m, or
// matrix entry; the composition's rounding is about 1e-16, an estimate's
// standard deviation 1e-9 or more) keeps the original's text.
struct OriginText {
  std::string xyz;
  std::optional<std::string> rpy;  // none: the original's rpy (or its absence) stands
};

OriginText origin_text(const TiXmlElement* origin, const Eigen::Isometry3d& t, const Eigen::Isometry3d& original) {
  constexpr double unchanged = 1e-12;
  std::vector<std::string> xyz_words = attribute_words(origin, "xyz");
  if (!origin || !origin->Attribute("xyz")) xyz_words = {"0", "0", "0"};  // URDF's default
  OriginText text;
  for (int k = 0; k < 3; ++k) {
    const bool kept = xyz_words.size() == 3 && std::abs(t.translation()[k] - original.translation()[k]) <= unchanged;
    text.xyz += (k == 0 ? "" : " ") +
                (kept ? xyz_words[static_cast<std::size_t>(k)] : format_number(tidy_computed(t.translation()[k])));
  }
  if ((t.linear() - original.linear()).cwiseAbs().maxCoeff() > unchanged) text.rpy = format_xyz(urdf_rpy(t.linear()));
  return text;
}

// The original's text changes only where an origin does, so that a diff of
// the two files shows the calibration and nothing else (an XML printer would
// re-indent and re-quote the whole file). TinyXML gives each element's line
// and column; parsed byte by byte (legacy encoding, tabs one column) the
// column is the byte within the line.
std::size_t byte_offset(const std::string& text, int row, int column) {
  std::size_t i = 0;
  for (int line = 1; line < row && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
    } else if (text[i] == '\r') {
      ++line;
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    }
  }
  return i + static_cast<std::size_t>(column - 1);
}

struct Edit {
  std::size_t at = 0, erase = 0;
  std::string insert;
};

struct TagAttribute {
  std::string name;
  std::size_t value_begin = 0, value_end = 0;
};

// The attributes of the start tag at `at` (its '<'), and where the tag's
// closing "/>" or ">" begins.
std::vector<TagAttribute> tag_attributes(const std::string& text, std::size_t at, std::size_t& close) {
  std::vector<TagAttribute> attributes;
  std::size_t i = at + 1;
  while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '/' && text[i] != '>') ++i;
  for (;;) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size() || text[i] == '/' || text[i] == '>') break;
    TagAttribute attribute;
    while (i < text.size() && text[i] != '=' && !std::isspace(static_cast<unsigned char>(text[i]))) attribute.name += text[i++];
    while (i < text.size() && (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == '=')) ++i;
    if (i >= text.size()) break;
    if (text[i] == '"' || text[i] == '\'') {
      const char quote = text[i];
      attribute.value_begin = ++i;
      while (i < text.size() && text[i] != quote) ++i;
      attribute.value_end = i++;
    } else {  // TinyXML also reads an unquoted value, up to a space or the tag's end
      attribute.value_begin = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '/' && text[i] != '>') ++i;
      attribute.value_end = i;
    }
    attributes.push_back(attribute);
  }
  close = i;
  return attributes;
}

// Edits that give the <origin> of `joint` (at `joint_at` in the text) the new text.
void origin_edits(const std::string& text, const TiXmlElement& joint, std::size_t joint_at, const OriginText& origin,
                  std::vector<Edit>& edits) {
  const TiXmlElement* element = joint.FirstChildElement("origin");
  if (!element) {
    std::size_t close = 0;
    (void)tag_attributes(text, joint_at, close);
    std::string fresh = "<origin xyz=\"" + origin.xyz + "\"";
    if (origin.rpy) fresh += " rpy=\"" + *origin.rpy + "\"";
    edits.push_back({close + 1, 0, fresh + "/>"});
    return;
  }
  const std::size_t at = byte_offset(text, element->Row(), element->Column());
  std::size_t close = 0;
  const std::vector<TagAttribute> attributes = tag_attributes(text, at, close);
  const auto set = [&](const char* name, const std::string& value) {
    for (const TagAttribute& a : attributes)
      if (a.name == name) {
        edits.push_back({a.value_begin, a.value_end - a.value_begin, value});
        return;
      }
    edits.push_back({close, 0, fmt::format(" {}=\"{}\"", name, value)});
  };
  set("xyz", origin.xyz);
  if (origin.rpy) set("rpy", *origin.rpy);
}

double difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace

Eigen::Vector3d urdf_rpy(const Eigen::Matrix3d& r) {
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  const double pitch = std::atan2(-r(2, 0), cos_pitch);
  // The roll that, with this yaw, gives r: Rz(-yaw) r = Ry(pitch) Rx(roll),
  // whose row 1 is (0, cos roll, -sin roll). Near pitch +-90 deg the yaw
  // comes from entries of size cos(pitch) and carries their rounding
  // amplified; a roll taken from the yaw makes up for it, where a roll from
  // r's own small entries would not (1e-9 off at cos(pitch) = 1e-7).
  const auto roll_given = [&](double yaw) {
    const double s = std::sin(yaw), c = std::cos(yaw);
    return std::atan2(s * r(0, 2) - c * r(1, 2), c * r(1, 1) - s * r(0, 1));
  };
  const auto rotation = [](double roll, double pitch_, double yaw) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(pitch_, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  };
  // At the lock itself only roll - yaw (or + yaw) is determined: yaw 0.
  double yaw = cos_pitch > 4 * std::numeric_limits<double>::epsilon() ? std::atan2(r(1, 0), r(0, 0)) : 0.0;
  double roll = roll_given(yaw);
  // A yaw within that rounding of a right angle is the right angle, if it
  // gives r as closely.
  if (const std::optional<double> right_angle = nearby_right_angle(yaw, cos_pitch)) {
    const double snapped_roll = roll_given(*right_angle);
    if ((rotation(snapped_roll, pitch, *right_angle) - r).cwiseAbs().maxCoeff() <=
        (rotation(roll, pitch, yaw) - r).cwiseAbs().maxCoeff() + 4 * std::numeric_limits<double>::epsilon()) {
      roll = snapped_roll;
      yaw = *right_angle;
    }
  }
  const auto snap = [](double v) { return std::abs(v) < 1e-15 ? 0.0 : v; };
  return {snap(roll), snap(pitch), snap(yaw)};
}

std::string calibrated_urdf(const std::string& original_xml, const UrdfChain& chain, const Model& calibrated) {
  // The model's joints must be the chain's moving joints, in order.
  std::vector<const UrdfJoint*> moving;
  for (const UrdfJoint& j : chain.joints)
    if (j.moves()) moving.push_back(&j);
  std::string chain_names, model_names;
  for (const UrdfJoint* j : moving) chain_names += (chain_names.empty() ? "" : ", ") + j->name;
  for (const Joint& j : calibrated.joints) model_names += (model_names.empty() ? "" : ", ") + j.variable;
  if (chain_names != model_names)
    throw UrdfError(fmt::format("{}: the chain '{}' -> '{}' has the joints ({}) but the model has ({}); export the "
                                "model calibrated from this chain",
                                chain.source, chain.base, chain.tip, chain_names, model_names));

  const JointFrames frames = joint_frames(calibrated);
  // New origins, per chain joint (none for the joints they leave as they are).
  // Each is taken from the model's own factors since the previous moving
  // joint (JointFrames::through and ::tool), not from frames in the base's
  // coordinates, whose rounding grows with the distance from the base.
  std::vector<std::optional<Eigen::Isometry3d>> origins(chain.joints.size());
  // The current parent link's frame in the model's frame after the previous
  // moving joint (at the base: in the base frame).
  Eigen::Isometry3d link = Eigen::Isometry3d::Identity();
  std::size_t next = 0;
  for (std::size_t k = 0; k < chain.joints.size(); ++k) {
    const UrdfJoint& j = chain.joints[k];
    if (!j.moves()) {
      if (k + 1 == chain.joints.size() && next == moving.size()) {
        origins[k] = link.inverse() * frames.tool;  // the last fixed joint carries the tool block
        link = frames.tool;
      } else {
        link = link * j.origin;
      }
      continue;
    }
    // Joint value 0 in the URDF is q = 0 in the model: the offset moves into the origin.
    const Eigen::Isometry3d alignment = joint_alignment(j);
    const Eigen::Vector3d model_axis = Eigen::Vector3d::Unit(static_cast<int>(calibrated.joints[next].axis));
    if ((alignment.linear().transpose() * model_axis - j.axis).norm() > 1e-9)
      throw UrdfError(fmt::format("{}: joint '{}' moves {} {} in the model but about ({}) in the URDF; export the model "
                                  "imported from this URDF",
                                  chain.source, j.name, calibrated.joints[next].type == JointType::Prismatic ? "along" : "about",
                                  axis_letter(calibrated.joints[next].axis), format_xyz(j.axis)));
    origins[k] = link.inverse() * frames.through[next] * alignment;
    link = alignment;
    ++next;
  }
  const double end_error = difference(link, frames.tool);
  if (end_error > 1e-12)
    throw UrdfError(fmt::format("{}: the calibrated model's end frame differs from link '{}' by {:.3g} (its tool "
                                "block), and no fixed joint after '{}' can carry it; give the URDF a fixed tool frame "
                                "(such as tool0) and export with --tip on it",
                                chain.source, chain.tip, end_error, moving.back()->name));

  TiXmlDocument doc;
  doc.SetTabSize(1);
  doc.Parse(original_xml.c_str(), nullptr, TIXML_ENCODING_LEGACY);
  if (doc.Error()) throw UrdfError(fmt::format("{}: XML error: {}", chain.source, doc.ErrorDesc()));
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw UrdfError(chain.source + ": no <robot> element");
  std::vector<Edit> edits;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (!name) continue;
    for (std::size_t k = 0; k < chain.joints.size(); ++k) {
      if (!origins[k] || chain.joints[k].name != name) continue;
      const std::size_t joint_at = byte_offset(original_xml, e->Row(), e->Column());
      if (original_xml.compare(joint_at, 6, "<joint") != 0)
        throw UrdfError(fmt::format("{}: cannot find joint '{}' at line {}, column {} of the text", chain.source, name,
                                    e->Row(), e->Column()));
      origin_edits(original_xml, *e, joint_at, origin_text(e->FirstChildElement("origin"), *origins[k], chain.joints[k].origin),
                   edits);
    }
  }
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.at > b.at; });
  std::string text = original_xml;
  for (const Edit& edit : edits) text.replace(edit.at, edit.erase, edit.insert);

  // The edited text must give the chain the new origins (to 1e-12 of the
  // origin's size: the decimals written carry 15 digits or more).
  const UrdfChain written = parse_urdf_chain(text, chain.source, {chain.base, chain.tip});
  for (std::size_t k = 0; k < chain.joints.size(); ++k) {
    if (!origins[k]) continue;
    const double off = difference(written.joints[k].origin, *origins[k]);
    if (!(off <= 1e-12 * (1.0 + origins[k]->translation().norm())))
      throw UrdfError(fmt::format("{}: the written origin of joint '{}' does not read back ({:.3g} off)", chain.source,
                                  chain.joints[k].name, off));
  }
  return text;
}

std::string model_urdf(const Model& model) {
  const JointFrames frames = joint_frames(model);
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += fmt::format("<robot name=\"{}\">\n  <link name=\"base_link\"/>\n", model.name.empty() ? "robot" : model.name);
  std::string parent = "base_link";
  for (std::size_t i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    const Eigen::Isometry3d& origin = frames.through[i];  // link i is the model's frame after joint i
    const std::string child = "link" + std::to_string(i + 1);
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(static_cast<int>(j.axis));
    out += fmt::format("  <link name=\"{}\"/>\n", child);
    out += fmt::format("  <joint name=\"{}\" type=\"{}\">\n", j.variable,
                       j.type == JointType::Prismatic ? "prismatic" : "revolute");
    out += fmt::format("    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n", parent, child);
    out += fmt::format("    <origin xyz=\"{}\" rpy=\"{}\"/>\n", format_xyz(origin.translation()),
                       format_xyz(urdf_rpy(origin.linear())));
    out += fmt::format("    <axis xyz=\"{}\"/>\n", format_xyz(axis));
    out += fmt::format("    <limit lower=\"{}\" upper=\"{}\" effort=\"0\" velocity=\"0\"/>\n  </joint>\n",
                       format_number(j.lower), format_number(j.upper));
    parent = child;
  }
  const Eigen::Isometry3d& tool = frames.tool;
  out += "  <link name=\"tip\"/>\n  <joint name=\"tip_joint\" type=\"fixed\">\n";
  out += fmt::format("    <parent link=\"{}\"/>\n    <child link=\"tip\"/>\n", parent);
  out += fmt::format("    <origin xyz=\"{}\" rpy=\"{}\"/>\n  </joint>\n</robot>\n", format_xyz(tool.translation()),
                     format_xyz(urdf_rpy(tool.linear())));
  return out;
}

}  // namespace kinsynth
