#include "mesher_param.h"

namespace capmesh::host {

std::optional<std::string> set_mesher_param(nlohmann::json& parameters, const std::string& kv) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) return "expected KEY=VALUE";
    const std::string key = kv.substr(0, eq), text = kv.substr(eq + 1);
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;

    nlohmann::json* at = &parameters;
    size_t from = 0;
    for (;;) {
        const size_t dot = key.find('.', from);
        const std::string part = key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
        if (part.empty()) return "'" + key + "' has an empty part";
        if (!at->is_object()) return "'" + key.substr(0, from ? from - 1 : 0) + "' is not an object";
        if (dot == std::string::npos) {
            (*at)[part] = std::move(value);
            return std::nullopt;
        }
        at = &(*at)[part];
        if (at->is_null()) *at = nlohmann::json::object();
        from = dot + 1;
    }
}

}  // namespace capmesh::host
