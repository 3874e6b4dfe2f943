#include "io/measurement_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "estimation/pose_inversion.hpp"
#include "kinsynth/runtime/so3.hpp"
#include "model/notation.hpp"
#include "parse/lexer.hpp"
#include "parse/parse_error.hpp"
#include "parse/text_file.hpp"

namespace kinsynth {
namespace {

// What one column of the file holds.
struct Column {
  enum class Kind { Joint, Position, Rotation, Quaternion, Weight, PositionSigma, RotationSigma, Ignored } kind;
  int index = 0;  // joint index, coordinate 0..2, or quaternion component 0..3 (w, x, y, z)
};

constexpr std::string_view quaternion_names[4] = {"qw", "qx", "qy", "qz"};
// How far a quaternion's norm may be from 1: 1 %, far beyond the rounding of
// the fewest digits a tracker writes (3 decimals: 2e-3 at most), far below
// any other data read as one.
constexpr double unit_quaternion_tolerance = 1e-2;

// "# units: mm deg" -> the text after "units:" and its column, or nullopt
// for any other line.
std::optional<std::pair<std::string_view, int>> unit_line(std::string_view line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line[i] != '#') return std::nullopt;
  i = line.find_first_not_of(" \t", i + 1);
  constexpr std::string_view key = "units:";
  if (i == std::string_view::npos || line.substr(i, key.size()) != key) return std::nullopt;
  i += key.size();
  std::string_view rest = line.substr(i);
  if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
  return std::pair{rest, static_cast<int>(i) + 1};
}

// One comma-separated field of a row: its text and first column.
struct Field {
  std::string_view text;
  int column;
};

std::vector<Field> comma_fields(std::string_view line) {
  std::vector<Field> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
      start = i + 1;
    }
  }
  return out;
}

// The characters of UTF-8 text (the lexer's columns count characters).
int characters(std::string_view text) {
  return static_cast<int>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

class TableReader {
 public:
  // With `joints_only`, the measured columns x, y, z (rx, ry, rz) may be
  // absent: a plan or a set of candidate poses.
  TableReader(const Model& model, std::string file, const MeasurementFormat& format, bool joints_only = false)
      : model_(model), file_(std::move(file)), format_(format), units_(format.units), joints_only_(joints_only) {}

  MeasurementTable read(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::string line;
    std::vector<Eigen::VectorXd> rows;
    std::vector<int> row_lines;  // each row's line, for errors found after reading
    int line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      if (const auto declared = unit_line(line)) {
        declare_units(declared->first, line_number, declared->second);
        continue;
      }
      if (has_ignored_ && line.substr(0, line.find('#')).find(',') != std::string::npos) {
        // Not tokenized whole: an ignored field may hold what is no token.
        rows.push_back(row_by_fields(line, line_number));
        row_lines.push_back(line_number);
        continue;
      }
      const std::vector<Token> tokens = tokenize_line(line, file_, line_number);
      if (tokens.front().kind == Token::Kind::End) continue;
      if (columns_.empty()) {
        reject_empty_fields(tokens, file_, line_number);
        header(tokens, line_number);
      } else {
        reject_empty_fields(tokens, file_, line_number);
        rows.push_back(row(tokens, line_number));
        row_lines.push_back(line_number);
      }
    }
    if (columns_.empty()) throw ParseError({file_, std::max(line_number, 1), 1}, "no header line (e.g. q1, q2, x, y, z)");
    if (rows.empty()) throw ParseError({file_, line_number, 1}, "no measurements after the header");
    return table(rows, row_lines);
  }

 private:
  MeasurementTable table(const std::vector<Eigen::VectorXd>& rows, const std::vector<int>& row_lines) const {
    MeasurementTable t;
    t.kind = orientation_ ? Measurement::Pose : Measurement::Position;
    t.quaternions = quaternions_;
    const auto m = static_cast<Eigen::Index>(rows.size());
    t.observations.configurations.resize(static_cast<Eigen::Index>(model_.dof()), m);
    t.observations.measured.resize(position_seen_ ? measurement_rows(t.kind) : 0, m);
    if (weight_seen_) t.observations.weights.resize(m);
    // Per-row sigmas: 1/sigma^2 per coordinate, as sigma_ref / sigma with
    // sigma_ref the smallest position sigma, so that the weighted position
    // residuals stay lengths (as with --position-sigma).
    Eigen::VectorXd position_sigma, rotation_sigma;
    if (position_sigma_seen_) position_sigma.resize(m);
    if (rotation_sigma_seen_) rotation_sigma.resize(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::VectorXd& r = rows[static_cast<std::size_t>(i)];
      Eigen::Vector4d q = Eigen::Vector4d::Zero();  // w, x, y, z
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        const Column& col = columns_[c];
        const double v = r[static_cast<Eigen::Index>(c)];
        if (col.kind == Column::Kind::Joint) t.observations.configurations(col.index, i) = v;
        if (col.kind == Column::Kind::Position) t.observations.measured(col.index, i) = v;
        if (col.kind == Column::Kind::Rotation) t.observations.measured(3 + col.index, i) = v;
        if (col.kind == Column::Kind::Quaternion) q[col.index] = v;
        if (col.kind == Column::Kind::Weight) t.observations.weights[i] = v;
        if (col.kind == Column::Kind::PositionSigma) position_sigma[i] = v;
        if (col.kind == Column::Kind::RotationSigma) rotation_sigma[i] = v;
      }
      if (quaternions_) {
        // Normalised here (row() refused a zero one); q and -q give the
        // same matrix, so the sign a tracker writes does not matter.
        const Eigen::Quaterniond unit = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
        t.observations.measured.col(i).tail<3>() = runtime::so3::log(unit.toRotationMatrix());
      }
    }
    if (position_sigma_seen_ && position_seen_) {
      const double reference = position_sigma.minCoeff();
      Eigen::MatrixXd& scale = t.observations.measurement_scale;
      scale.resize(t.observations.measured.rows(), m);
      scale.topRows<3>() = (reference * position_sigma.cwiseInverse()).transpose().replicate<3, 1>();
      if (rotation_sigma_seen_) scale.bottomRows<3>() = (reference * rotation_sigma.cwiseInverse()).transpose().replicate<3, 1>();
    }
    if (format_.inverse_poses) {
      invert_poses(t.observations);
      // Rotating a position of the size of the largest double can overflow.
      for (Eigen::Index i = 0; i < m; ++i)
        if (!t.observations.measured.col(i).allFinite())
          throw ParseError({file_, row_lines[static_cast<std::size_t>(i)], 1},
                           "--inverse-poses: the inverse of this pose is not finite (its position is near the "
                           "largest number a double holds)");
    }
    return t;
  }

  void declare_units(std::string_view text, int line, int column) {
    if (!columns_.empty())
      throw ParseError({file_, line, column}, "the units must be declared before the header line");
    if (file_declared_) throw ParseError({file_, line, column}, "the units are declared twice");
    file_declared_ = true;
    const UnitDeclaration d = parse_unit_declaration(text, file_, line, column);
    if (d.empty()) throw ParseError({file_, line, column}, "'# units:' names no unit (e.g. '# units: mm deg')");
    const auto merge = [&](const std::optional<UnitDeclaration::Entry>& given, std::optional<UnitDeclaration::Entry>& have) {
      if (!given) return;
      if (have && have->unit.to_si != given->unit.to_si)
        throw ParseError({file_, line, given->column}, "the file declares " + given->name + " but " + format_.units_source +
                                                    " says " + have->name + "; they must agree");
      have = given;
    };
    merge(d.length, units_.length);
    merge(d.angle, units_.angle);
  }

  // What header name `name` holds, after the --columns map.
  std::string role_of(const std::string& name) {
    for (std::size_t k = 0; k < format_.columns.size(); ++k)
      if (format_.columns[k].first == name) {
        mapped_[k] = true;
        return format_.columns[k].second;
      }
    return name;
  }

  void header(const std::vector<Token>& tokens, int line) {
    mapped_.assign(format_.columns.size(), false);
    std::vector<bool> joint_seen(model_.dof(), false);
    // Each coordinate once: a repeated one would leave another unread.
    std::array<bool, 3> position_seen{}, rotation_seen{};
    std::array<bool, 4> quaternion_seen{};
    for (std::size_t i = 0; tokens[i].kind != Token::Kind::End; ++i) {
      const Token& t = tokens[i];
      if (t.kind == Token::Kind::Punct && t.text == ",") continue;
      if (t.kind != Token::Kind::Word)
        throw ParseError({file_, line, t.column}, "expected a column name in the header, found '" + t.text + "'");
      const std::string role = role_of(t.text);
      names_.push_back(t.text);
      const std::string shown = role == t.text ? "'" + t.text + "'" : "'" + t.text + "' (" + role + ")";
      const auto once = [&](bool& seen) {
        if (seen) throw ParseError({file_, line, t.column}, "column " + shown + " given twice");
        seen = true;
      };
      Column c{};
      const auto quaternion = std::find(std::begin(quaternion_names), std::end(quaternion_names), role);
      if (role == "ignore") {
        c = {Column::Kind::Ignored, 0};
        has_ignored_ = true;
      } else if (const auto j = model_.find_joint(role)) {
        std::vector<bool>::reference seen = joint_seen[*j];
        if (seen) throw ParseError({file_, line, t.column}, "column " + shown + " given twice");
        seen = true;
        c = {Column::Kind::Joint, static_cast<int>(*j)};
      } else if (role == "x" || role == "y" || role == "z" || role == "rx" || role == "ry" || role == "rz") {
        const bool rotation = role.size() == 2;
        const int coordinate = role.back() - 'x';
        once((rotation ? rotation_seen : position_seen)[static_cast<std::size_t>(coordinate)]);
        c = {rotation ? Column::Kind::Rotation : Column::Kind::Position, coordinate};
      } else if (quaternion != std::end(quaternion_names)) {
        const auto k = static_cast<int>(quaternion - std::begin(quaternion_names));
        once(quaternion_seen[static_cast<std::size_t>(k)]);
        c = {Column::Kind::Quaternion, k};
      } else if (role == "weight") {
        once(weight_seen_);
        c = {Column::Kind::Weight, 0};
      } else if (role == "sigma_p" || role == "sigma_r") {
        const bool position = role == "sigma_p";
        once(position ? position_sigma_seen_ : rotation_sigma_seen_);
        c = {position ? Column::Kind::PositionSigma : Column::Kind::RotationSigma, 0};
        (position ? position_sigma_column_ : rotation_sigma_column_) = t.column;
      } else {
        throw ParseError({file_, line, t.column},
                         "unknown column " + shown +
                             " (expected the model's joint variables, x, y, z, optionally rx, ry, rz or qw, qx, qy, qz, "
                             "weight, sigma_p and sigma_r; map other names with --columns NAME=x,..., NAME=ignore)");
      }
      columns_.push_back(c);
    }
    value_column_.assign(columns_.size(), 1);
    for (std::size_t k = 0; k < format_.columns.size(); ++k)
      if (!mapped_[k])
        throw ParseError({file_, line, 1}, "--columns maps '" + format_.columns[k].first +
                                               "', which the header does not have");
    for (std::size_t j = 0; j < model_.dof(); ++j)
      if (!joint_seen[j]) throw ParseError({file_, line, 1}, "missing column for joint '" + model_.joints[j].variable + "'");
    const auto count = [](const auto& seen) { return std::count(seen.begin(), seen.end(), true); };
    if (joints_only_ && count(position_seen) == 0 && count(rotation_seen) == 0 && count(quaternion_seen) == 0) return;
    if (count(position_seen) != 3) throw ParseError({file_, line, 1}, "the header needs the columns x, y and z once each");
    if (count(rotation_seen) != 0 && count(rotation_seen) != 3)
      throw ParseError({file_, line, 1}, "a pose needs all of rx, ry and rz");
    if (count(quaternion_seen) != 0 && count(quaternion_seen) != 4)
      throw ParseError({file_, line, 1}, "a quaternion needs all of qw, qx, qy and qz");
    if (count(rotation_seen) != 0 && count(quaternion_seen) != 0)
      throw ParseError({file_, line, 1}, "give the orientation once: rx, ry, rz or qw, qx, qy, qz");
    quaternions_ = count(quaternion_seen) == 4;
    orientation_ = quaternions_ || count(rotation_seen) == 3;
    position_seen_ = true;
    // Orientation is weighed against position: a pose's sigmas come in pairs.
    if (rotation_sigma_seen_ && !orientation_)
      throw ParseError({file_, line, rotation_sigma_column_}, "column sigma_r: the file measures positions only");
    if (rotation_sigma_seen_ && !position_sigma_seen_)
      throw ParseError({file_, line, rotation_sigma_column_}, "column sigma_r needs sigma_p too; the two are weighed against each other");
    if (position_sigma_seen_ && orientation_ && !rotation_sigma_seen_)
      throw ParseError({file_, line, 1}, "column sigma_p: pose data need sigma_r too, to weigh orientation against position");
    if (format_.inverse_poses && !orientation_)
      throw ParseError({file_, line, 1}, "--inverse-poses: the file measures positions only; an inverse needs poses "
                                         "(x, y, z and rx, ry, rz or qw, qx, qy, qz)");
    // Sigmas of the target in the camera do not carry over to the inverse:
    // its position noise takes the orientation's times the distance.
    if (format_.inverse_poses && position_sigma_seen_)
      throw ParseError({file_, line, position_sigma_column_},
                       "column sigma_p with --inverse-poses: the sigmas of the inverted poses differ from the "
                       "file's (their position takes the orientation noise times the target's distance); weigh "
                       "them with --position-sigma and --orientation-sigma instead");
  }

  // A row of a file with ignored columns: split at commas first, so that an
  // ignored field may hold anything (an id "P12", a time "12:04:31.5").
  Eigen::VectorXd row_by_fields(const std::string& line, int line_number) {
    std::string_view text = line;
    if (const auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    const std::vector<Field> fields = comma_fields(text);
    if (fields.size() != columns_.size())
      throw ParseError({file_, line_number, fields.back().column},
                       std::to_string(columns_.size()) + " values expected, found " + std::to_string(fields.size()));
    Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(columns_.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (columns_[c].kind == Column::Kind::Ignored) continue;
      std::vector<Token> tokens = tokenize_line(fields[c].text, file_, line_number);
      for (Token& t : tokens) t.column += fields[c].column - 1;
      if (tokens.front().kind == Token::Kind::End)
        throw ParseError({file_, line_number, fields[c].column}, "empty field");
      std::size_t i = 0;
      values[static_cast<Eigen::Index>(c)] = value(tokens, i, c, line_number);
      if (tokens[i + 1].kind != Token::Kind::End)
        throw ParseError({file_, line_number, tokens[i + 1].column},
                         "one value per field expected, found '" + tokens[i + 1].text + "'");
    }
    check_quaternion(values, line_number);
    return values;
  }

  Eigen::VectorXd row(const std::vector<Token>& tokens, int line) {
    Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(columns_.size()));
    std::size_t count = 0;
    for (std::size_t i = 0; tokens[i].kind != Token::Kind::End; ++i) {
      const Token& t = tokens[i];
      if (t.kind == Token::Kind::Punct && t.text == ",") continue;
      if (count == columns_.size())
        throw ParseError({file_, line, t.column}, "more values than the header's " + std::to_string(columns_.size()) + " columns");
      if (columns_[count].kind == Column::Kind::Ignored) {
        // Blank-separated: an ignored field is one number (with its unit) or
        // one word; a token that continues it without a blank (a time
        // "12:04:31", an id "P-12") would be read as the next column's.
        if (t.kind == Token::Kind::Number && tokens[i + 1].kind == Token::Kind::Word) ++i;
        const Token& next = tokens[i + 1];
        if (next.kind != Token::Kind::End && next.column == tokens[i].column + characters(tokens[i].text) &&
            !(next.kind == Token::Kind::Punct && next.text == ","))
          throw ParseError({file_, line, t.column},
                           "column '" + names_[count] + "' is ignored, but in a blank-separated file an ignored value "
                           "must be one word or one number, and '" + next.text + "' continues it; separate the "
                           "columns with commas, where an ignored field may hold anything");
        ++count;
        continue;
      }
      values[static_cast<Eigen::Index>(count)] = value(tokens, i, count, line);
      ++count;
    }
    if (count != columns_.size())
      throw ParseError({file_, line, tokens.back().column},
                       std::to_string(columns_.size()) + " values expected, found " + std::to_string(count));
    check_quaternion(values, line);
    return values;
  }

  // The value at tokens[i] (a number and its optional unit, i left on the
  // last token read) for column `c`, in SI units.
  double value(const std::vector<Token>& tokens, std::size_t& i, std::size_t c, int line) {
    const Token& t = tokens[i];
    if (t.kind != Token::Kind::Number) throw ParseError({file_, line, t.column}, "expected a number, found '" + t.text + "'");
    value_column_[c] = t.column;
    const Column& col = columns_[c];
    double v = t.number;
    if (col.kind == Column::Kind::Quaternion || col.kind == Column::Kind::Weight) {
      if (tokens[i + 1].kind == Token::Kind::Word)
        throw ParseError({file_, line, tokens[i + 1].column},
                         std::string(col.kind == Column::Kind::Weight ? "a weight" : "a quaternion component") +
                             " has no unit");
      if (col.kind == Column::Kind::Weight && !(v > 0))
        throw ParseError({file_, line, t.column}, "a weight must be positive, got '" + t.text + "'");
      return v;
    }
    if (is_sigma(col) && !(v > 0))
      throw ParseError({file_, line, t.column},
                       std::string(col.kind == Column::Kind::PositionSigma ? "sigma_p" : "sigma_r") +
                           " must be positive, got '" + t.text + "'");
    const Motion dim = dimension(col);
    if (tokens[i + 1].kind == Token::Kind::Word) {
      const Token& u = tokens[++i];
      const auto unit = find_unit(u.text);
      if (!unit) throw ParseError({file_, line, u.column}, "unknown unit '" + u.text + "' (expected m, cm, mm, rad or deg)");
      if (unit->dimension != dim)
        throw ParseError({file_, line, u.column}, "this column holds " + std::string(dimension_name(dim)) + "s (units " +
                                                      std::string(unit_names(dim)) + ")");
      return v * unit->to_si;
    }
    const auto& declared = dim == Motion::Translation ? units_.length : units_.angle;
    return declared ? v * declared->unit.to_si : v;
  }

  // A quaternion has a direction only when it is not zero (nor so small
  // that normalising it would amplify rounding). A tracker's quaternions are
  // unit ones up to the rounding of their digits; one whose norm is off by
  // more than unit_quaternion_tolerance is not a rotation written with
  // fewer digits but other data (a column mapped to the wrong role, a
  // scaled export), and is refused rather than normalised into a rotation.
  void check_quaternion(const Eigen::VectorXd& values, int line) const {
    if (!quaternions_) return;
    double norm2 = 0;
    int column = 1;
    for (std::size_t c = 0; c < columns_.size(); ++c)
      if (columns_[c].kind == Column::Kind::Quaternion) {
        norm2 += values[static_cast<Eigen::Index>(c)] * values[static_cast<Eigen::Index>(c)];
        if (columns_[c].index == 0) column = value_column_[c];
      }
    const double norm = std::sqrt(norm2);
    if (!(norm > 1e-6))
      throw ParseError({file_, line, column},
                       "the quaternion qw, qx, qy, qz is zero (norm " + format_number(norm) + "): it gives no orientation");
    if (!(std::abs(norm - 1.0) <= unit_quaternion_tolerance))
      throw ParseError({file_, line, column}, "the quaternion qw, qx, qy, qz has norm " + format_number(norm) +
                                                  ", not 1 (a unit quaternion within 1 %): is a column mapped to the "
                                                  "wrong role?");
  }

  static bool is_sigma(const Column& c) {
    return c.kind == Column::Kind::PositionSigma || c.kind == Column::Kind::RotationSigma;
  }

  Motion dimension(const Column& c) const {
    if (c.kind == Column::Kind::Position || c.kind == Column::Kind::PositionSigma) return Motion::Translation;
    if (c.kind == Column::Kind::Rotation || c.kind == Column::Kind::RotationSigma) return Motion::Rotation;
    return model_.joints[static_cast<std::size_t>(c.index)].type == JointType::Revolute ? Motion::Rotation
                                                                                       : Motion::Translation;
  }

  const Model& model_;
  std::string file_;
  const MeasurementFormat& format_;
  UnitDeclaration units_;
  std::vector<Column> columns_;
  std::vector<std::string> names_;  // each column's name in the header
  std::vector<bool> mapped_;
  std::vector<int> value_column_;  // of each column's value in the row being read
  bool joints_only_ = false;
  bool file_declared_ = false;
  bool has_ignored_ = false;
  bool orientation_ = false;
  bool quaternions_ = false;
  bool weight_seen_ = false;
  bool position_sigma_seen_ = false, rotation_sigma_seen_ = false;
  int rotation_sigma_column_ = 1, position_sigma_column_ = 1;
  bool position_seen_ = false;
};

}  // namespace

UnitDeclaration parse_unit_declaration(std::string_view text, const std::string& file, int line, int first_column) {
  UnitDeclaration d;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ' || text[i] == '\t' || text[i] == ',') {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && text[end] != ' ' && text[end] != '\t' && text[end] != ',') ++end;
    const std::string word(text.substr(i, end - i));
    const SourceLocation place{file, line, first_column + static_cast<int>(i)};
    const auto unit = find_unit(word);
    if (!unit) throw ParseError(place, "'" + word + "' is not a unit (expected a length m, cm, mm and/or an angle rad, deg)");
    auto& slot = unit->dimension == Motion::Translation ? d.length : d.angle;
    if (slot) throw ParseError(place, "two " + std::string(dimension_name(unit->dimension)) + " units, '" + slot->name +
                                          "' and '" + word + "'");
    slot = UnitDeclaration::Entry{word, *unit, place.column};
    i = end;
  }
  return d;
}

std::vector<std::pair<std::string, std::string>> parse_column_map(std::string_view text, const std::string& what) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Field& f : comma_fields(text)) {
    const std::string_view entry = f.text;
    const std::size_t b = entry.find_first_not_of(" \t"), e = entry.find_last_not_of(" \t");
    const SourceLocation place{what, 1, f.column};
    if (b == std::string_view::npos) throw ParseError(place, "empty entry (expected NAME=ROLE, e.g. X=x)");
    const std::string_view item = entry.substr(b, e - b + 1);
    const std::size_t eq = item.find('=');
    const auto trim = [](std::string_view s) {
      const std::size_t l = s.find_first_not_of(" \t"), r = s.find_last_not_of(" \t");
      return l == std::string_view::npos ? std::string() : std::string(s.substr(l, r - l + 1));
    };
    if (eq == std::string_view::npos)
      throw ParseError(place, "'" + std::string(item) + "' is not NAME=ROLE (e.g. X=x, point=ignore)");
    const std::string name = trim(item.substr(0, eq)), role = trim(item.substr(eq + 1));
    if (name.empty() || role.empty()) throw ParseError(place, "'" + std::string(item) + "' needs a name and a role");
    for (const auto& [n, r] : out)
      if (n == name) throw ParseError(place, "column '" + name + "' mapped twice");
    out.emplace_back(name, role);
  }
  return out;
}

MeasurementTable parse_measurements(const Model& model, std::string_view text, const std::string& file,
                                    const MeasurementFormat& format) {
  return TableReader(model, file, format).read(text);
}

MeasurementTable load_measurements(const Model& model, const std::filesystem::path& path, const MeasurementFormat& format) {
  return parse_measurements(model, read_text_file(path, "measurement file"), path.string(), format);
}

Eigen::MatrixXd parse_configurations(const Model& model, std::string_view text, const std::string& file) {
  const MeasurementFormat format;
  return TableReader(model, file, format, true).read(text).observations.configurations;
}

Eigen::MatrixXd load_configurations(const Model& model, const std::filesystem::path& path) {
  return parse_configurations(model, read_text_file(path, "configuration file"), path.string());
}

std::string format_configurations(const Model& model, const Eigen::MatrixXd& configurations, const std::string& comment) {
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    out += model.joints[j].variable + (j + 1 < model.joints.size() ? ", " : "\n");
  for (Eigen::Index i = 0; i < configurations.cols(); ++i)
    for (Eigen::Index j = 0; j < configurations.rows(); ++j)
      out += format_number(configurations(j, i)) + (j + 1 < configurations.rows() ? ", " : "\n");
  return out;
}

std::string format_measurements(const Model& model, const MeasurementTable& table, const std::string& comment,
                                const MeasurementLayout& layout) {
  const UnitDeclaration& u = layout.units;
  const double length = u.length ? u.length->unit.to_si : 1.0, angle = u.angle ? u.angle->unit.to_si : 1.0;
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  if (!u.empty()) {
    out += "# units:";
    if (u.length) out += " " + u.length->name;
    if (u.angle) out += " " + u.angle->name;
    out += "\n";
  }
  const Observations& o = table.observations;
  const bool pose = table.kind == Measurement::Pose;
  const bool weights = o.weights.size() == o.configurations.cols() && o.weights.size() > 0;
  if (layout.point_ids) out += "point, ";
  for (const Joint& j : model.joints) out += j.variable + ", ";
  out += "x, y, z";
  if (pose) out += layout.quaternions ? ", qw, qx, qy, qz" : ", rx, ry, rz";
  out += weights ? ", weight\n" : "\n";
  const auto joint_scale = [&](std::size_t j) { return model.joints[j].type == JointType::Revolute ? angle : length; };
  for (Eigen::Index i = 0; i < o.configurations.cols(); ++i) {
    if (layout.point_ids) out += std::to_string(i + 1) + ", ";
    for (Eigen::Index j = 0; j < o.configurations.rows(); ++j)
      out += format_number(o.configurations(j, i) / joint_scale(static_cast<std::size_t>(j))) + ", ";
    for (Eigen::Index r = 0; r < 3; ++r) out += format_number(o.measured(r, i) / length) + (r < 2 ? ", " : "");
    if (pose && layout.quaternions) {
      Eigen::Quaterniond q(runtime::so3::exp(o.measured.col(i).tail<3>()));
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      out += ", " + format_number(q.w()) + ", " + format_number(q.x()) + ", " + format_number(q.y()) + ", " +
             format_number(q.z());
    } else if (pose) {
      for (Eigen::Index r = 3; r < 6; ++r) out += ", " + format_number(o.measured(r, i) / angle);
    }
    if (weights) out += ", " + format_number(o.weights[i]);
    out += "\n";
  }
  return out;
}

}  // namespace kinsynth
