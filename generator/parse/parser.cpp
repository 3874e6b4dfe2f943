#include "parse/parser.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "model/model_builder.hpp"
#include "model/value_range.hpp"
#include "parse/dh_table.hpp"
#include "parse/lexer.hpp"
#include "parse/text_file.hpp"
#include "parse/units.hpp"

namespace kinsynth {
namespace {

std::optional<Elementary> elementary_word(std::string_view w) {
  if (w.size() != 2 || (w[0] != 'T' && w[0] != 'R')) return std::nullopt;
  const Motion m = w[0] == 'T' ? Motion::Translation : Motion::Rotation;
  switch (w[1]) {
    case 'x': return Elementary{m, Axis::X};
    case 'y': return Elementary{m, Axis::Y};
    case 'z': return Elementary{m, Axis::Z};
    default: return std::nullopt;
  }
}

// Block indices are written with at most six digits.
constexpr int max_block_index = 999999;

std::optional<int> all_digits(std::string_view s) {
  if (s.empty() || s.size() > 6) return std::nullopt;
  int v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return v;
}

// A statement whose effect waits until the whole file is read, so that the
// order of statements in a file does not matter.
struct PendingAssignment {
  std::string name;
  double value;
  std::optional<Unit> unit;
  SourceLocation name_at, value_at;
};
struct PendingLimits {
  std::string variable;
  double lower, upper;
  std::optional<Unit> lower_unit, upper_unit;
  SourceLocation variable_at, lower_at, upper_at;
};

class Parser {
 public:
  Parser(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  Model run() {
    std::istringstream in{std::string(text_)};
    std::string line;
    while (std::getline(in, line)) {
      ++line_number_;
      tokens_ = tokenize_line(line, file_, line_number_);
      at_ = 0;
      if (dh_) {
        dh_line();
      } else {
        statement();
      }
    }
    if (dh_)
      throw ParseError(dh_->opened_at, "DH table is not closed: expected 'end' before the end of the file");
    if (builder_.peek().factors.empty())
      throw ParseError({file_, std::max(line_number_, 1), 1},
                       "the model has no factors: expected a 'chain' line or a 'dh' table");
    apply_assignments();
    apply_limits();
    return std::move(builder_).build();
  }

 private:
  // --- token helpers -------------------------------------------------------
  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(at_ + ahead, tokens_.size() - 1)];
  }
  const Token& take() { return tokens_[std::min(at_++, tokens_.size() - 1)]; }
  SourceLocation loc(const Token& t) const { return {file_, line_number_, t.column}; }
  [[noreturn]] void fail(const Token& t, const std::string& message) const {
    throw ParseError(loc(t), message);
  }
  static std::string describe(const Token& t) {
    return t.kind == Token::Kind::End ? "end of line" : "'" + t.text + "'";
  }
  bool is_punct(const Token& t, char c) const {
    return t.kind == Token::Kind::Punct && t.text.size() == 1 && t.text[0] == c;
  }
  void expect_punct(char c, const std::string& what) {
    if (!is_punct(peek(), c)) fail(peek(), "expected '" + std::string(1, c) + "' " + what + ", found " + describe(peek()));
    take();
  }
  void expect_end() {
    if (peek().kind != Token::Kind::End) fail(peek(), "expected end of line, found " + describe(peek()));
  }
  bool take_fixed_mark() {
    if (peek().kind != Token::Kind::FixedMark) return false;
    take();
    return true;
  }
  std::string expect_word(const std::string& what) {
    if (peek().kind != Token::Kind::Word) fail(peek(), "expected " + what + ", found " + describe(peek()));
    return take().text;
  }

  // A number with an optional unit word after it.
  struct Quantity {
    double value;
    std::optional<Unit> unit;
    SourceLocation at;
  };
  Quantity quantity(const std::string& what) {
    if (peek().kind != Token::Kind::Number) fail(peek(), "expected " + what + ", found " + describe(peek()));
    const Token& n = take();
    Quantity q{n.number, std::nullopt, loc(n)};
    if (peek().kind == Token::Kind::Word) {
      const Token& u = take();
      q.unit = find_unit(u.text);
      if (!q.unit) fail(u, "unknown unit '" + u.text + "' (expected m, cm, mm, rad or deg)");
    }
    return q;
  }
  double to_si(const Quantity& q, Motion dimension, const std::string& of) const {
    if (q.unit && q.unit->dimension != dimension)
      throw ParseError(q.at, std::string(dimension_name(dimension)) + " expected for " + of +
                                 " (units " + std::string(unit_names(dimension)) + "), found an " +
                                 std::string(dimension_name(q.unit->dimension)));
    const double si = q.unit ? q.value * q.unit->to_si : q.value;
    if (!(std::abs(si) <= max_model_magnitude))
      throw ParseError(q.at, fmt::format("value {} of {} is out of range: a model's lengths and angles lie within "
                                         "+-{} (m or rad)",
                                         si, of, max_model_magnitude));
    return si;
  }

  // --- statements ----------------------------------------------------------
  void statement() {
    const Token& first = peek();
    if (first.kind == Token::Kind::End) return;
    if (first.kind != Token::Kind::Word)
      fail(first, "expected a statement (robot, chain, dh, limits, tool or NAME = value), found " + describe(first));
    if (is_punct(peek(1), '=')) return assignment();
    if (first.text == "robot") return robot();
    if (first.text == "chain") return chain();
    if (first.text == "dh") return dh_header();
    if (first.text == "limits") return limits();
    if (first.text == "tool") return tool();
    fail(first, "unknown statement '" + first.text + "' (expected robot, chain, dh, limits, tool or NAME = value)");
  }

  void robot() {
    take();
    const Token& name = peek();
    if (seen_robot_) fail(name, "robot name given twice");
    builder_.set_name(expect_word("a robot name"));
    seen_robot_ = true;
    expect_end();
  }

  void assignment() {
    const Token& name = take();
    take();  // '='
    const Quantity q = quantity("a value after '='");
    expect_end();
    const auto [first, added] = assignment_lines_.emplace(name.text, line_number_);
    if (!added)
      fail(name, "nominal value of '" + name.text + "' given twice (first at line " +
                     std::to_string(first->second) + ")");
    assignments_.push_back({name.text, q.value, q.unit, loc(name), q.at});
  }

  void limits() {
    take();
    const Token& var = peek();
    PendingLimits l;
    l.variable = expect_word("a joint variable after 'limits'");
    l.variable_at = loc(var);
    const Quantity lo = quantity("a lower limit");
    const Quantity hi = quantity("an upper limit");
    expect_end();
    l.lower = lo.value;
    l.upper = hi.value;
    l.lower_unit = lo.unit;
    l.upper_unit = hi.unit;
    l.lower_at = lo.at;
    l.upper_at = hi.at;
    if (!limited_variables_.insert(l.variable).second) fail(var, "limits of '" + l.variable + "' given twice");
    limits_.push_back(l);
  }

  void tool() {
    const Token& kw = take();
    if (builder_.peek().tool_point) fail(kw, "tool point given twice");
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
      if (i > 0 && is_punct(peek(), ',')) take();
      p[i] = to_si(quantity("three coordinates after 'tool'"), Motion::Translation, "a tool point");
    }
    expect_end();
    builder_.set_tool_point(p);
  }

  // --- chain ---------------------------------------------------------------
  void chain() {
    take();
    if (is_punct(peek(), ':')) take();
    if (peek().kind == Token::Kind::End) fail(peek(), "expected factors after 'chain'");
    while (peek().kind != Token::Kind::End) factor();
  }

  void factor() {
    const Token& t = peek();
    if (is_punct(t, '[')) return block();
    if (is_punct(t, ']')) fail(t, "unbalanced ']': no block is open");
    if (t.kind != Token::Kind::Word)
      fail(t, "expected a factor (Tx..Rz with a block index, a joint such as Rz(q1), or a [block]_i), found " +
                  describe(t));
    const Token word = take();
    if (const auto e = elementary_word(word.text)) {
      if (!is_punct(peek(), '('))
        fail(peek(), "expected '(' after '" + word.text + "' for a joint or a constant, or a block index as in '" +
                         word.text + "1'");
      return joint_or_constant(word, *e);
    }
    if (word.text.size() > 2) {
      const auto e = elementary_word(word.text.substr(0, 2));
      const auto index = all_digits(std::string_view(word.text).substr(2));
      if (e && index) {
        add_parameter(word, *e, *index, take_fixed_mark());
        return;
      }
    }
    fail(word, "unknown factor '" + word.text + "' (expected Tx, Ty, Tz, Rx, Ry or Rz)");
  }

  void block() {
    const Token open = take();
    std::vector<std::pair<Token, bool>> members;
    while (!is_punct(peek(), ']')) {
      const Token& m = peek();
      if (m.kind == Token::Kind::End)
        fail(open, "unbalanced '[': the block is not closed on this line");
      if (m.kind != Token::Kind::Word || !elementary_word(m.text))
        fail(m, "expected a block member (Tx, Ty, Tz, Rx, Ry or Rz), found " + describe(m));
      Token member = take();
      members.emplace_back(member, take_fixed_mark());
    }
    const Token& close = take();
    if (members.empty()) fail(close, "empty block: expected at least one of Tx, Ty, Tz, Rx, Ry, Rz");
    const Token& sub = peek();
    std::optional<int> index;
    if (sub.kind == Token::Kind::Word && sub.text.starts_with('_'))
      index = all_digits(std::string_view(sub.text).substr(1));
    if (!index) fail(sub, "expected a block index such as '_1' after ']', found " + describe(sub));
    take();
    const bool all_fixed = take_fixed_mark();
    for (const auto& [member, fixed] : members)
      add_parameter(member, *elementary_word(member.text), *index, fixed || all_fixed);
  }

  void joint_or_constant(const Token& word, Elementary e) {
    const Token open = take();  // '('
    const Token& inner = peek();
    if (is_punct(inner, ')')) fail(inner, "joint without variable: expected a name such as q1 inside '" + word.text + "()'");
    if (inner.kind == Token::Kind::Word) {
      const Token var = take();
      expect_punct(')', "to close the joint '" + word.text + "(" + var.text + "'");
      const bool fixed = take_fixed_mark();
      try {
        builder_.add_joint(e, var.text, 0.0, fixed);
      } catch (const ModelError& err) {
        fail(var, err.what());
      }
      return;
    }
    if (inner.kind == Token::Kind::Number) {
      const Quantity q = quantity("a constant value");
      expect_punct(')', "to close the constant '" + word.text + "('");
      if (peek().kind == Token::Kind::FixedMark) fail(peek(), "a constant factor is always fixed; remove the mark");
      builder_.add_constant(e, to_si(q, e.motion, "the constant " + word.text));
      return;
    }
    if (inner.kind == Token::Kind::End) fail(open, "unbalanced '(': not closed on this line");
    fail(inner, "expected a joint variable or a constant inside '" + word.text + "()', found " + describe(inner));
  }

  void add_parameter(const Token& at, Elementary e, int block, bool fixed) {
    try {
      builder_.add_parameter(e, block, 0.0, fixed);
    } catch (const ModelError& err) {
      fail(at, err.what());
    }
    max_block_ = std::max(max_block_, block);
  }

  // --- DH tables -----------------------------------------------------------
  struct OpenTable {
    DhConvention convention;
    SourceLocation opened_at;
    std::vector<DhRow> rows;
    std::vector<SourceLocation> row_at;
  };

  void dh_header() {
    const Token kw = take();
    const Token& conv = peek();
    const std::string name = expect_word("'standard' or 'modified' after 'dh'");
    DhConvention c;
    if (name == "standard") {
      c = DhConvention::Standard;
    } else if (name == "modified") {
      c = DhConvention::Modified;
    } else {
      fail(conv, "unknown DH convention '" + name + "' (expected standard or modified)");
    }
    expect_end();
    dh_ = OpenTable{c, loc(kw), {}, {}};
  }

  void dh_line() {
    const Token& first = peek();
    if (first.kind == Token::Kind::End) return;
    if (first.kind == Token::Kind::Word && first.text == "end") {
      take();
      expect_end();
      close_table();
      return;
    }
    DhRow row;
    row.variable = expect_word("a joint variable, or 'end' to close the DH table");
    const Token& type = peek();
    const std::string t = expect_word("the joint type R or P");
    if (t == "R") {
      row.type = JointType::Revolute;
    } else if (t == "P") {
      row.type = JointType::Prismatic;
    } else {
      fail(type, "unknown joint type '" + t + "' (expected R or P)");
    }
    row.a = to_si(quantity("a (link length)"), Motion::Translation, "a");
    row.alpha = to_si(quantity("alpha (link twist)"), Motion::Rotation, "alpha");
    row.d = to_si(quantity("d (link offset)"), Motion::Translation, "d");
    row.theta = to_si(quantity("theta (joint angle offset)"), Motion::Rotation, "theta");
    expect_end();
    dh_->rows.push_back(row);
    dh_->row_at.push_back(loc(first));
  }

  void close_table() {
    if (dh_->rows.empty()) throw ParseError(dh_->opened_at, "DH table has no rows");
    const std::size_t first_new = builder_.peek().parameters.size();
    // Row by row, so that a duplicate name is reported at the row that
    // brings it; each row advances the block index by one.
    for (std::size_t r = 0; r < dh_->rows.size(); ++r) {
      if (max_block_ + static_cast<long long>(r) + 1 > max_block_index)
        throw ParseError(dh_->row_at[r], "this row's block index " + std::to_string(max_block_ + r + 1) +
                                             " exceeds the largest block index, " + std::to_string(max_block_index));
      try {
        append_dh_table(builder_, dh_->convention, {dh_->rows[r]}, max_block_ + static_cast<int>(r));
      } catch (const ModelError& err) {
        throw ParseError(dh_->row_at[r], err.what());
      }
    }
    const std::vector<Parameter>& parameters = builder_.peek().parameters;
    for (std::size_t i = first_new; i < parameters.size(); ++i)
      if (parameters[i].role != ParameterRole::JointOffset) max_block_ = std::max(max_block_, parameters[i].block);
    dh_.reset();
  }

  // --- deferred statements -------------------------------------------------
  void apply_assignments() {
    Model& m = builder_.edit();
    std::unordered_map<std::string_view, std::size_t> parameter_index;
    for (std::size_t i = 0; i < m.parameters.size(); ++i) parameter_index.emplace(m.parameters[i].name, i);
    for (const PendingAssignment& a : assignments_) {
      const auto found = parameter_index.find(a.name);
      const auto index = found == parameter_index.end() ? std::nullopt : std::optional(found->second);
      if (!index) {
        std::string hint;
        if (joint_index().contains(a.name)) hint = " (a joint variable has no nominal value; set its offset d" + a.name + ")";
        throw ParseError(a.name_at, "unknown parameter '" + a.name + "'" + hint);
      }
      Parameter& p = m.parameters[*index];
      p.nominal = to_si({a.value, a.unit, a.value_at}, p.motion.motion, "'" + a.name + "'");
    }
  }

  // Joint variable -> index, built once when a deferred statement needs it.
  const std::unordered_map<std::string_view, std::size_t>& joint_index() {
    if (!joint_index_) {
      joint_index_.emplace();
      const std::vector<Joint>& joints = builder_.peek().joints;
      for (std::size_t i = 0; i < joints.size(); ++i) joint_index_->emplace(joints[i].variable, i);
    }
    return *joint_index_;
  }

  void apply_limits() {
    for (const PendingLimits& l : limits_) {
      const auto found = joint_index().find(l.variable);
      const auto j = found == joint_index().end() ? std::nullopt : std::optional(found->second);
      if (!j) throw ParseError(l.variable_at, "unknown joint variable '" + l.variable + "'");
      const Motion dim = builder_.peek().joints[*j].type == JointType::Revolute ? Motion::Rotation
                                                                               : Motion::Translation;
      const double lo = to_si({l.lower, l.lower_unit, l.lower_at}, dim, "the limits of " + l.variable);
      const double hi = to_si({l.upper, l.upper_unit, l.upper_at}, dim, "the limits of " + l.variable);
      if (!(lo < hi))
        throw ParseError(l.lower_at, "empty joint range for '" + l.variable + "': lower limit must be below the upper");
      builder_.set_limits(*j, lo, hi);
    }
  }

  std::string_view text_;
  std::string file_;
  ModelBuilder builder_;
  std::vector<Token> tokens_;
  std::size_t at_ = 0;
  int line_number_ = 0;
  bool seen_robot_ = false;
  int max_block_ = 0;
  std::optional<OpenTable> dh_;
  std::vector<PendingAssignment> assignments_;
  std::vector<PendingLimits> limits_;
  std::unordered_map<std::string, int> assignment_lines_;  // name -> line of its assignment
  std::unordered_set<std::string> limited_variables_;
  std::optional<std::unordered_map<std::string_view, std::size_t>> joint_index_;
};

}  // namespace

Model parse_model(std::string_view text, const std::string& file) { return Parser(text, file).run(); }

Model load_model(const std::filesystem::path& path) {
  return parse_model(read_text_file(path, "model file"), path.string());
}

}  // namespace kinsynth
