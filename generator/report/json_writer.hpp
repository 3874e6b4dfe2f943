// A small streaming JSON writer: objects, arrays, strings, numbers, booleans
// and null, with commas and escaping handled; enough for the reports.
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace kinsynth {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // The next value's name inside an object.
  JsonWriter& key(std::string_view name);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  // Shortest form that reads back to the same double; null when not finite
  // (JSON has no infinity or NaN).
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(long v);
  JsonWriter& value(bool v);
  JsonWriter& null();
  // An array of strings.
  JsonWriter& value(const std::vector<std::string>& strings);
  // An array of numbers (e.g. an Eigen vector's data()).
  JsonWriter& value(std::span<const double> numbers);

  // One named scalar of a row of members; the text is copied at once, so a
  // temporary string may be named.
  using Member = std::pair<std::string_view, std::variant<std::string_view, double, int, long, bool>>;
  // Members of the open object, in order: a record written in one call.
  JsonWriter& members(std::initializer_list<Member> named);
  // An object holding just these members.
  JsonWriter& object(std::initializer_list<Member> named);

  // `s` as a JSON string literal, quotes and escapes included.
  static std::string quote(std::string_view s);

  // The document; an object or array still open is an InternalError.
  const std::string& str() const;

 private:
  void before_value();
  // An object or array: its opening or closing bracket.
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);
  std::string out_;
  // One entry per open container: whether it already holds an element.
  std::vector<bool> has_element_;
  bool after_key_ = false;
};

}  // namespace kinsynth
