// The JSON writer against hand-written documents.
#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>

#include "error/internal_error.hpp"
#include "report/json_writer.hpp"

using namespace kinsynth;

TEST_CASE("objects, arrays, escapes and numbers") {
  JsonWriter w;
  w.begin_object().key("name").value("a \"b\"\\\n").key("values").begin_array().value(1).value(0.25).value(-1e-15);
  w.value(std::numeric_limits<double>::infinity()).end_array().key("ok").value(true).key("none").null();
  w.key("nested").begin_object().key("x").begin_array().end_array().end_object().end_object();
  CHECK(w.str() == R"({"name":"a \"b\"\\\n","values":[1,0.25,-1e-15,null],"ok":true,"none":null,"nested":{"x":[]}})");
}

TEST_CASE("doubles are written in a form that reads back exactly") {
  JsonWriter w;
  w.begin_array().value(0.1).value(1.0 / 3.0).end_array();
  CHECK(w.str() == "[0.1,0.3333333333333333]");
}

TEST_CASE("an unfinished document is refused") {
  JsonWriter w;
  w.begin_object();
  CHECK_THROWS_AS((void)w.str(), kinsynth::InternalError);
}

TEST_CASE("a record of members is the same document as its keys and values one by one") {
  JsonWriter by_members;
  by_members.begin_object().members({{"name", std::string("q1")}, {"n", 3}, {"seed", 7L}, {"sigma", 0.25}, {"ok", false}});
  by_members.key("rows").begin_array().object({{"a", "x"}}).object({}).end_array().end_object();
  CHECK(by_members.str() == R"({"name":"q1","n":3,"seed":7,"sigma":0.25,"ok":false,"rows":[{"a":"x"},{}]})");
}
