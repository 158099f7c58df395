// The host's JSON Schema checker: each keyword it implements, and its refusal
// of the ones it does not, so a schema is never checked in part.
#include "json_schema_check.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using capmesh::host::check_against_schema;
using capmesh::host::unsupported_keyword;
using nlohmann::json;

namespace {

std::string error_of(const json& instance, const char* schema) {
    const auto e = check_against_schema(instance, json::parse(schema));
    return e ? e->pointer + ": " + e->message : "";
}

json read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return json::parse(text.str());
}

}  // namespace

TEST_CASE("the schema checker asserts every keyword it knows", "[smoke][host]") {
    CHECK(error_of(json{{"name", "ab1"}}, R"({"properties": {"name": {"pattern": "^[a-z]+$"}}})") ==
          R"(/name: must match the pattern "^[a-z]+$", not "ab1")");
    CHECK(error_of(json{{"name", "abc"}}, R"({"properties": {"name": {"pattern": "^[a-z]+$"}}})").empty());
    CHECK(error_of(json{{"3", 1}, {"x", 2}}, R"({"propertyNames": {"pattern": "^[0-9]+$"}})") ==
          R"(/x: the key "x" must match the pattern "^[0-9]+$", not "x")");
    CHECK(error_of(json{{"a7", "s"}}, R"({"patternProperties": {"^a": {"type": "number"}}, "additionalProperties": false})") ==
          R"(/a7: must be a number, not "s")");
    CHECK(error_of(json{{"b", 1}}, R"({"patternProperties": {"^a": {"type": "number"}}, "additionalProperties": false})") ==
          R"(/b: unknown key "b")");
    CHECK(error_of(json("héllo"), R"({"maxLength": 4})") == ": must have at most 4 characters");
    CHECK(error_of(json("héllo"), R"({"maxLength": 5})").empty());  // characters, not bytes
    CHECK(error_of(json(0.3), R"({"multipleOf": 0.1})").empty());
    CHECK(error_of(json(0.35), R"({"multipleOf": 0.1})") == ": must be a multiple of 0.1, not 0.35");
    CHECK(error_of(json::array({1, 2, 1}), R"({"uniqueItems": true})") == "/2: repeats item 0");
    CHECK(error_of(json::array({1, "x"}), R"({"prefixItems": [{"type": "number"}], "items": {"type": "string"}})").empty());
    CHECK(error_of(json::array({1, 2}), R"({"prefixItems": [{"type": "number"}], "items": {"type": "string"}})") ==
          "/1: must be a string, not 2");
    CHECK(error_of(json::object(), R"({"minProperties": 1})") == ": must have at least 1 keys");
    CHECK(error_of(json{{"a", 1}}, R"({"dependentRequired": {"a": ["b"]}})") == R"(: "a" needs "b" too)");
    CHECK(error_of(json(5), R"({"allOf": [{"minimum": 1}, {"maximum": 4}]})") == ": must be at most 4, not 5");
    CHECK(error_of(json(5), R"({"oneOf": [{"minimum": 1}, {"maximum": 9}]})") ==
          ": matches 2 of the alternatives, not exactly one");
    CHECK(error_of(json(5), R"({"oneOf": [{"minimum": 1}, {"maximum": 2}]})").empty());
    CHECK(error_of(json(5), R"({"not": {"type": "integer"}})") == R"(: must not match {"type":"integer"})");
}

TEST_CASE("a schema using a keyword the checker does not implement is refused, not half checked", "[smoke][host]") {
    CHECK(unsupported_keyword(json::parse(R"({"type": "object", "if": {}, "then": {}})")) == "the keyword \"if\" at /if");
    CHECK(unsupported_keyword(json::parse(R"({"properties": {"a": {"contains": {}}}})")) ==
          "the keyword \"contains\" at /properties/a/contains");
    CHECK(unsupported_keyword(json::parse(R"({"anyOf": [{}, {"unevaluatedProperties": false}]})")) ==
          "the keyword \"unevaluatedProperties\" at /anyOf/1/unevaluatedProperties");
    CHECK(unsupported_keyword(json::parse(R"({"$ref": "other.json#/a"})")) ==
          "a $ref that is not a pointer into the same schema at /$ref");
    CHECK(unsupported_keyword(json::parse(R"({"pattern": "(unclosed"})")) ==
          "a pattern the checker cannot read, \"(unclosed\", at /pattern");
    CHECK_FALSE(unsupported_keyword(json::parse(R"({"title": "t", "description": "d", "default": 1, "type": "integer"})")));
}

TEST_CASE("capmesh's own schemas use only keywords the checker implements", "[smoke][host]") {
    for (const char* name : {"job.schema.json", "report.schema.json", "nurbs-model.schema.json"}) {
        INFO(name);
        CHECK_FALSE(unsupported_keyword(read(std::string(CAPMESH_SOURCE_DIR) + "/schemas/" + name)));
    }
}
