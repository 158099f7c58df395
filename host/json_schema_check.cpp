#include "json_schema_check.h"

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
        }
        if (v.is_string())
            if (auto m = s.find("minLength"); m != s.end() && v.get<std::string>().size() < m->get<size_t>())
                return SchemaError{at, "must have at least " + m->dump() + " characters"};
        if (v.is_array()) {
            if (auto m = s.find("minItems"); m != s.end() && v.size() < m->get<size_t>())
                return SchemaError{at, "must have at least " + m->dump() + (m->get<size_t>() == 1 ? " item" : " items")};
            if (auto m = s.find("maxItems"); m != s.end() && v.size() > m->get<size_t>())
                return SchemaError{at, "must have at most " + m->dump() + (m->get<size_t>() == 1 ? " item" : " items")};
            if (auto items = s.find("items"); items != s.end())
                for (size_t i = 0; i < v.size(); ++i)
                    if (auto e = check(v[i], *items, at + "/" + std::to_string(i))) return e;
        }
        if (v.is_object()) {
            if (auto req = s.find("required"); req != s.end())
                for (const auto& name : *req)
                    if (!v.contains(name.get<std::string>()))
                        return SchemaError{at, "the required key \"" + name.get<std::string>() + "\" is missing"};
            const json* props = s.contains("properties") ? &s.at("properties") : nullptr;
            const auto extra = s.find("additionalProperties");
            for (const auto& [key, value] : v.items()) {
                const std::string here = at + "/" + escape(key);
                if (props && props->contains(key)) {
                    if (auto e = check(value, props->at(key), here)) return e;
                } else if (extra != s.end()) {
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
        }
        if (auto any = s.find("anyOf"); any != s.end() && any->is_array()) {
            std::optional<SchemaError> first;
            for (const auto& option : *any) {
                auto e = check(v, option, at);
                if (!e) return std::nullopt;
                if (!first) first = e;
            }
            return first;
        }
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

std::optional<SchemaError> check_against_schema(const nlohmann::json& instance, const nlohmann::json& schema,
                                                const std::string& base) {
    return Checker(schema).check(instance, schema, base);
}

}  // namespace capmesh::host
