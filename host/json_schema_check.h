// A JSON Schema checker for the subset of draft 2020-12 that capmesh's own
// schemas and plugin parameter schemas use: type, enum, const, properties,
// required, additionalProperties, items, minItems, maxItems, minimum,
// maximum, exclusiveMinimum, exclusiveMaximum, minLength, anyOf, $ref to
// "#/$defs/...". (Debian packages no C++ validator; the tests check the same
// files with Python's jsonschema, independently.) Unknown keywords are
// ignored, as the specification says.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace capmesh::host {

struct SchemaError {
    std::string pointer;  // JSON pointer into the instance, "" for the root
    std::string message;
};

// The first violation, or nothing. `base` prefixes the reported pointers.
std::optional<SchemaError> check_against_schema(const nlohmann::json& instance, const nlohmann::json& schema,
                                                const std::string& base = "");

}  // namespace capmesh::host
