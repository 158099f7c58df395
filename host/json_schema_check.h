// A JSON Schema checker for draft 2020-12, complete for the keywords it
// knows: type, enum, const, multipleOf, minimum, maximum, exclusiveMinimum,
// exclusiveMaximum, minLength, maxLength, pattern, minItems, maxItems,
// uniqueItems, items, prefixItems, required, minProperties, maxProperties,
// dependentRequired, properties, patternProperties, additionalProperties,
// propertyNames, allOf, anyOf, oneOf, not and $ref within the schema, beside
// annotations. A schema using any other keyword (if/then/else, contains,
// unevaluatedProperties, $dynamicRef, ...) is refused by unsupported_keyword
// before use, never half checked: the host refuses a plugin whose parameter
// schema does. Debian packages no C++ validator of 2020-12 (valijson 1.0
// stops at draft 7); the tests check the same files with Python's
// jsonschema, independently.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>
#include <string>

namespace capmesh::host {

struct SchemaError {
    std::string pointer;  // JSON pointer into the instance, "" for the root
    std::string message;
};

// What in `schema` this checker does not implement ("the keyword \"if\" at
// /properties/a"), or nothing when it checks all of it.
std::optional<std::string> unsupported_keyword(const nlohmann::json& schema);

// The first violation, or nothing. `base` prefixes the reported pointers.
std::optional<SchemaError> check_against_schema(const nlohmann::json& instance, const nlohmann::json& schema,
                                                const std::string& base = "");

}  // namespace capmesh::host
