#include "io/measurement_file.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "parse/lexer.hpp"
#include "parse/parse_error.hpp"
#include "model/notation.hpp"
#include "parse/text_file.hpp"
#include "parse/units.hpp"

namespace kinsynth {
namespace {

// What one column of the file holds.
struct Column {
  enum class Kind { Joint, Position, Rotation } kind;
  int index;  // joint index or coordinate 0..2
};

class TableReader {
 public:
  // With `joints_only`, the measured columns x, y, z (rx, ry, rz) may be
  // absent: a plan or a set of candidate poses.
  TableReader(const Model& model, std::string file, bool joints_only = false)
      : model_(model), file_(std::move(file)), joints_only_(joints_only) {}

  MeasurementTable read(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::string line;
    std::vector<Eigen::VectorXd> rows;
    int line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      const std::vector<Token> tokens = tokenize_line(line, file_, line_number);
      if (tokens.front().kind == Token::Kind::End) continue;
      reject_empty_fields(tokens, file_, line_number);
      if (columns_.empty()) {
        header(tokens, line_number);
      } else {
        rows.push_back(row(tokens, line_number));
      }
    }
    if (columns_.empty()) throw ParseError({file_, std::max(line_number, 1), 1}, "no header line (e.g. q1, q2, x, y, z)");
    if (rows.empty()) throw ParseError({file_, line_number, 1}, "no measurements after the header");
    MeasurementTable t;
    t.kind = has_rotation_ ? Measurement::Pose : Measurement::Position;
    const auto m = static_cast<Eigen::Index>(rows.size());
    t.observations.configurations.resize(static_cast<Eigen::Index>(model_.dof()), m);
    t.observations.measured.resize(position_seen_ ? measurement_rows(t.kind) : 0, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::VectorXd& r = rows[static_cast<std::size_t>(i)];
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        const Column& col = columns_[c];
        const double v = r[static_cast<Eigen::Index>(c)];
        if (col.kind == Column::Kind::Joint) t.observations.configurations(col.index, i) = v;
        if (col.kind == Column::Kind::Position) t.observations.measured(col.index, i) = v;
        if (col.kind == Column::Kind::Rotation) t.observations.measured(3 + col.index, i) = v;
      }
    }
    return t;
  }

 private:
  void header(const std::vector<Token>& tokens, int line) {
    std::vector<bool> joint_seen(model_.dof(), false);
    // Each coordinate once: a repeated one would leave another unread.
    std::array<bool, 3> position_seen{}, rotation_seen{};
    for (std::size_t i = 0; tokens[i].kind != Token::Kind::End; ++i) {
      const Token& t = tokens[i];
      if (t.kind == Token::Kind::Punct && t.text == ",") continue;
      if (t.kind != Token::Kind::Word)
        throw ParseError({file_, line, t.column}, "expected a column name in the header, found '" + t.text + "'");
      Column c{};
      if (const auto j = model_.find_joint(t.text)) {
        if (joint_seen[*j]) throw ParseError({file_, line, t.column}, "column '" + t.text + "' given twice");
        joint_seen[*j] = true;
        c = {Column::Kind::Joint, static_cast<int>(*j)};
      } else if (t.text == "x" || t.text == "y" || t.text == "z" || t.text == "rx" || t.text == "ry" ||
                 t.text == "rz") {
        const bool rotation = t.text.size() == 2;
        const int coordinate = t.text.back() - 'x';
        bool& seen = (rotation ? rotation_seen : position_seen)[static_cast<std::size_t>(coordinate)];
        if (seen) throw ParseError({file_, line, t.column}, "column '" + t.text + "' given twice");
        seen = true;
        c = {rotation ? Column::Kind::Rotation : Column::Kind::Position, coordinate};
      } else {
        throw ParseError({file_, line, t.column}, "unknown column '" + t.text +
                                                      "' (expected the model's joint variables, x, y, z and optionally rx, ry, rz)");
      }
      columns_.push_back(c);
    }
    for (std::size_t j = 0; j < model_.dof(); ++j)
      if (!joint_seen[j]) throw ParseError({file_, line, 1}, "missing column for joint '" + model_.joints[j].variable + "'");
    const auto count = [](const std::array<bool, 3>& seen) { return std::count(seen.begin(), seen.end(), true); };
    if (joints_only_ && count(position_seen) == 0 && count(rotation_seen) == 0) return;
    if (count(position_seen) != 3) throw ParseError({file_, line, 1}, "the header needs the columns x, y and z once each");
    if (count(rotation_seen) != 0 && count(rotation_seen) != 3)
      throw ParseError({file_, line, 1}, "a pose needs all of rx, ry and rz");
    has_rotation_ = count(rotation_seen) == 3;
    position_seen_ = true;
  }

  Eigen::VectorXd row(const std::vector<Token>& tokens, int line) {
    Eigen::VectorXd values(static_cast<Eigen::Index>(columns_.size()));
    std::size_t count = 0;
    for (std::size_t i = 0; tokens[i].kind != Token::Kind::End; ++i) {
      const Token& t = tokens[i];
      if (t.kind == Token::Kind::Punct && t.text == ",") continue;
      if (t.kind != Token::Kind::Number)
        throw ParseError({file_, line, t.column}, "expected a number, found '" + t.text + "'");
      if (count == columns_.size())
        throw ParseError({file_, line, t.column}, "more values than the header's " + std::to_string(columns_.size()) + " columns");
      double v = t.number;
      const Motion dim = dimension(columns_[count]);
      if (tokens[i + 1].kind == Token::Kind::Word) {
        const Token& u = tokens[++i];
        const auto unit = find_unit(u.text);
        if (!unit) throw ParseError({file_, line, u.column}, "unknown unit '" + u.text + "' (expected m, cm, mm, rad or deg)");
        if (unit->dimension != dim)
          throw ParseError({file_, line, u.column}, "this column holds " + std::string(dimension_name(dim)) + "s (units " +
                                                        std::string(unit_names(dim)) + ")");
        v *= unit->to_si;
      }
      values[static_cast<Eigen::Index>(count++)] = v;
    }
    if (count != columns_.size())
      throw ParseError({file_, line, tokens.back().column},
                       std::to_string(columns_.size()) + " values expected, found " + std::to_string(count));
    return values;
  }

  Motion dimension(const Column& c) const {
    if (c.kind == Column::Kind::Position) return Motion::Translation;
    if (c.kind == Column::Kind::Rotation) return Motion::Rotation;
    return model_.joints[static_cast<std::size_t>(c.index)].type == JointType::Revolute ? Motion::Rotation
                                                                                       : Motion::Translation;
  }

  const Model& model_;
  std::string file_;
  std::vector<Column> columns_;
  bool joints_only_ = false;
  bool has_rotation_ = false;
  bool position_seen_ = false;
};

}  // namespace

MeasurementTable parse_measurements(const Model& model, std::string_view text, const std::string& file) {
  return TableReader(model, file).read(text);
}

MeasurementTable load_measurements(const Model& model, const std::filesystem::path& path) {
  return parse_measurements(model, read_text_file(path, "measurement file"), path.string());
}

Eigen::MatrixXd parse_configurations(const Model& model, std::string_view text, const std::string& file) {
  return TableReader(model, file, true).read(text).observations.configurations;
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

std::string format_measurements(const Model& model, const MeasurementTable& table, const std::string& comment) {
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  for (const Joint& j : model.joints) out += j.variable + ", ";
  out += table.kind == Measurement::Pose ? "x, y, z, rx, ry, rz\n" : "x, y, z\n";
  const Observations& o = table.observations;
  for (Eigen::Index i = 0; i < o.configurations.cols(); ++i) {
    for (Eigen::Index j = 0; j < o.configurations.rows(); ++j) out += format_number(o.configurations(j, i)) + ", ";
    for (Eigen::Index r = 0; r < o.measured.rows(); ++r)
      out += format_number(o.measured(r, i)) + (r + 1 < o.measured.rows() ? ", " : "\n");
  }
  return out;
}

}  // namespace kinsynth
