#include "json_schema_check.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

namespace capmesh::host {

namespace {

using nlohmann::json;

std::string escape(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
}

bool has_type(const json& v, const std::string& type) {
    if (type == "object") return v.is_object();
    if (type == "array") return v.is_array();
    if (type == "string") return v.is_string();
    if (type == "boolean") return v.is_boolean();
    if (type == "null") return v.is_null();
    if (type == "integer") return v.is_number_integer() || (v.is_number_float() && v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())));
    if (type == "number") return v.is_number();
    return false;
}

std::string shown(const json& v) {
    std::string s = v.dump();
    return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

// Characters, not bytes, as JSON Schema counts string lengths.
size_t code_points(const std::string& text) {
    size_t n = 0;
    for (const unsigned char c : text) n += (c & 0xc0) != 0x80;
    return n;
}

// JSON Schema patterns are ECMA-262 regular expressions, not anchored.
bool matches(const std::string& text, const std::string& pattern) {
    try {
        return std::regex_search(text, std::regex(pattern, std::regex::ECMAScript));
    } catch (const std::regex_error&) {
        return false;  // refused when the schema was read (unsupported_keyword)
    }
}

class Checker {
public:
    explicit Checker(const json& root) : root_(root) {}

    std::optional<SchemaError> check(const json& v, const json& s, const std::string& at) const {
        if (s.is_boolean()) {
            if (!s.get<bool>()) return SchemaError{at, "is not allowed here"};
            return std::nullopt;
        }
        if (!s.is_object()) return std::nullopt;
        if (auto ref = s.find("$ref"); ref != s.end() && ref->is_string()) {
            const std::string r = ref->get<std::string>();
            if (r.rfind("#/", 0) == 0) {
                const json::json_pointer p(r.substr(1));
                if (root_.contains(p))
                    if (auto e = check(v, root_.at(p), at)) return e;
            }
        }
        if (auto t = s.find("type"); t != s.end()) {
            bool ok = false;
            std::string names;
            for (const auto& type : t->is_array() ? *t : json::array({*t})) {
                ok = ok || has_type(v, type.get<std::string>());
                names += (names.empty() ? "" : " or ") + type.get<std::string>();
            }
            if (!ok) return SchemaError{at, "must be " + article(names) + ", not " + shown(v)};
        }
        if (auto e = s.find("enum"); e != s.end() && e->is_array()) {
            bool found = false;
            std::string names;
            for (const auto& x : *e) {
                found = found || x == v;
                names += (names.empty() ? "" : ", ") + x.dump();
            }
            if (!found) return SchemaError{at, "must be one of " + names + ", not " + shown(v)};
        }
        if (auto c = s.find("const"); c != s.end() && *c != v) return SchemaError{at, "must be " + c->dump()};
        if (v.is_number()) {
            const double x = v.get<double>();
            if (auto m = s.find("minimum"); m != s.end() && x < m->get<double>())
                return SchemaError{at, "must be at least " + m->dump() + ", not " + shown(v)};
            if (auto m = s.find("maximum"); m != s.end() && x > m->get<double>())
                return SchemaError{at, "must be at most " + m->dump() + ", not " + shown(v)};
            if (auto m = s.find("exclusiveMinimum"); m != s.end() && x <= m->get<double>())
                return SchemaError{at, "must be greater than " + m->dump() + ", not " + shown(v)};
            if (auto m = s.find("exclusiveMaximum"); m != s.end() && x >= m->get<double>())
                return SchemaError{at, "must be less than " + m->dump() + ", not " + shown(v)};
            if (auto m = s.find("multipleOf"); m != s.end() && m->get<double>() > 0) {
                const double q = x / m->get<double>();
                if (std::fabs(q - std::round(q)) > 1e-9 * std::max(1.0, std::fabs(q)))
                    return SchemaError{at, "must be a multiple of " + m->dump() + ", not " + shown(v)};
            }
        }
        if (v.is_string()) {
            const std::string text = v.get<std::string>();
            const size_t length = code_points(text);
            if (auto m = s.find("minLength"); m != s.end() && length < m->get<size_t>())
                return SchemaError{at, "must have at least " + m->dump() + " characters"};
            if (auto m = s.find("maxLength"); m != s.end() && length > m->get<size_t>())
                return SchemaError{at, "must have at most " + m->dump() + " characters"};
            if (auto m = s.find("pattern"); m != s.end() && !matches(text, m->get<std::string>()))
                return SchemaError{at, "must match the pattern " + m->dump() + ", not " + shown(v)};
        }
        if (v.is_array()) {
            if (auto m = s.find("minItems"); m != s.end() && v.size() < m->get<size_t>())
                return SchemaError{at, "must have at least " + m->dump() + (m->get<size_t>() == 1 ? " item" : " items")};
            if (auto m = s.find("maxItems"); m != s.end() && v.size() > m->get<size_t>())
                return SchemaError{at, "must have at most " + m->dump() + (m->get<size_t>() == 1 ? " item" : " items")};
            if (auto m = s.find("uniqueItems"); m != s.end() && m->is_boolean() && m->get<bool>())
                for (size_t i = 0; i < v.size(); ++i)
                    for (size_t j = i + 1; j < v.size(); ++j)
                        if (v[i] == v[j]) return SchemaError{at + "/" + std::to_string(j), "repeats item " + std::to_string(i)};
            size_t first = 0;
            if (auto prefix = s.find("prefixItems"); prefix != s.end() && prefix->is_array())
                for (; first < v.size() && first < prefix->size(); ++first)
                    if (auto e = check(v[first], (*prefix)[first], at + "/" + std::to_string(first))) return e;
            if (auto items = s.find("items"); items != s.end())
                for (size_t i = first; i < v.size(); ++i)
                    if (auto e = check(v[i], *items, at + "/" + std::to_string(i))) return e;
        }
        if (v.is_object()) {
            if (auto req = s.find("required"); req != s.end())
                for (const auto& name : *req)
                    if (!v.contains(name.get<std::string>()))
                        return SchemaError{at, "the required key \"" + name.get<std::string>() + "\" is missing"};
            if (auto m = s.find("minProperties"); m != s.end() && v.size() < m->get<size_t>())
                return SchemaError{at, "must have at least " + m->dump() + " keys"};
            if (auto m = s.find("maxProperties"); m != s.end() && v.size() > m->get<size_t>())
                return SchemaError{at, "must have at most " + m->dump() + " keys"};
            if (auto dep = s.find("dependentRequired"); dep != s.end() && dep->is_object())
                for (const auto& [key, needs] : dep->items())
                    if (v.contains(key))
                        for (const auto& name : needs)
                            if (!v.contains(name.get<std::string>()))
                                return SchemaError{at, "\"" + key + "\" needs \"" + name.get<std::string>() + "\" too"};
            const json* props = s.contains("properties") ? &s.at("properties") : nullptr;
            const json* patterns = s.contains("patternProperties") ? &s.at("patternProperties") : nullptr;
            const auto extra = s.find("additionalProperties");
            const auto names = s.find("propertyNames");
            for (const auto& [key, value] : v.items()) {
                const std::string here = at + "/" + escape(key);
                if (names != s.end())
                    if (auto e = check(json(key), *names, here)) return SchemaError{here, "the key \"" + key + "\" " + e->message};
                bool matched = false;
                if (props && props->contains(key)) {
                    matched = true;
                    if (auto e = check(value, props->at(key), here)) return e;
                }
                if (patterns)
                    for (const auto& [pattern, sub] : patterns->items())
                        if (matches(key, pattern)) {
                            matched = true;
                            if (auto e = check(value, sub, here)) return e;
                        }
                if (matched || extra == s.end()) continue;
                if (extra->is_boolean() && !extra->get<bool>()) {
                    std::string known;
                    if (props)
                        for (const auto& [k, unused] : props->items()) {
                            (void)unused;
                            known += (known.empty() ? "" : ", ") + k;
                        }
                    return SchemaError{here, "unknown key \"" + key + "\"" + (known.empty() ? "" : " (known: " + known + ")")};
                }
                if (auto e = check(value, *extra, here)) return e;
            }
        }
        if (auto all = s.find("allOf"); all != s.end() && all->is_array())
            for (const auto& option : *all)
                if (auto e = check(v, option, at)) return e;
        if (auto any = s.find("anyOf"); any != s.end() && any->is_array()) {
            std::optional<SchemaError> first;
            bool passed = false;
            for (const auto& option : *any) {
                auto e = check(v, option, at);
                if (!e) {
                    passed = true;
                    break;
                }
                if (!first) first = e;
            }
            if (!passed) return first;
        }
        if (auto one = s.find("oneOf"); one != s.end() && one->is_array()) {
            std::optional<SchemaError> first;
            size_t passed = 0;
            for (const auto& option : *one) {
                auto e = check(v, option, at);
                if (!e) ++passed;
                else if (!first) first = e;
            }
            if (passed == 0) return first;
            if (passed > 1) return SchemaError{at, "matches " + std::to_string(passed) + " of the alternatives, not exactly one"};
        }
        if (auto no = s.find("not"); no != s.end() && !check(v, *no, at))
            return SchemaError{at, "must not match " + shown(*no)};
        return std::nullopt;
    }

private:
    static std::string article(const std::string& names) {
        const char c = names.empty() ? 'x' : names[0];
        return (c == 'a' || c == 'i' || c == 'o' ? "an " : "a ") + names;
    }
    const json& root_;
};

}  // namespace

namespace {

// Every keyword the checker implements, and the ones that only annotate.
const std::set<std::string>& known_keywords() {
    static const std::set<std::string> k = {
        "type", "enum", "const", "multipleOf", "maximum", "exclusiveMaximum", "minimum", "exclusiveMinimum",
        "maxLength", "minLength", "pattern", "maxItems", "minItems", "uniqueItems", "maxProperties", "minProperties",
        "required", "dependentRequired", "properties", "patternProperties", "additionalProperties", "propertyNames",
        "items", "prefixItems", "allOf", "anyOf", "oneOf", "not", "$ref",
        // annotations and structure: no assertion to make
        "$schema", "$id", "$defs", "$comment", "title", "description", "default", "examples", "deprecated",
        "readOnly", "writeOnly", "format"};
    return k;
}

std::optional<std::string> unsupported_in(const nlohmann::json& s, const std::string& at) {
    if (s.is_boolean()) return std::nullopt;
    if (!s.is_object()) return "a schema that is neither an object nor a boolean at " + (at.empty() ? "/" : at);
    for (const auto& [key, value] : s.items()) {
        const std::string here = at + "/" + escape(key);
        if (!known_keywords().count(key)) return "the keyword \"" + key + "\" at " + here;
        if (key == "$ref" && (!value.is_string() || value.get<std::string>().rfind("#/", 0) != 0))
            return "a $ref that is not a pointer into the same schema at " + here;
        if (key == "pattern" || key == "patternProperties") {
            std::vector<std::string> patterns;
            if (key == "pattern") patterns.push_back(value.get<std::string>());
            else
                for (const auto& item : value.items()) patterns.push_back(item.key());
            for (const std::string& p : patterns) {
                try {
                    std::regex check(p, std::regex::ECMAScript);
                } catch (const std::regex_error&) {
                    return "a pattern the checker cannot read, \"" + p + "\", at " + here;
                }
            }
        }
        // Subschemas.
        if (key == "properties" || key == "patternProperties" || key == "$defs") {
            for (const auto& [name, sub] : value.items())
                if (auto u = unsupported_in(sub, here + "/" + escape(name))) return u;
        } else if (key == "additionalProperties" || key == "propertyNames" || key == "items" || key == "not") {
            if (auto u = unsupported_in(value, here)) return u;
        } else if (key == "prefixItems" || key == "allOf" || key == "anyOf" || key == "oneOf") {
            for (size_t i = 0; i < value.size(); ++i)
                if (auto u = unsupported_in(value[i], here + "/" + std::to_string(i))) return u;
        }
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::string> unsupported_keyword(const nlohmann::json& schema) { return unsupported_in(schema, ""); }

std::optional<SchemaError> check_against_schema(const nlohmann::json& instance, const nlohmann::json& schema,
                                                const std::string& base) {
    return Checker(schema).check(instance, schema, base);
}

}  // namespace capmesh::host
