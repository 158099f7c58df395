#include "make_model_command.h"

#include "atomic_file.h"
#include "exit_codes.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <iostream>

namespace capmesh::host {

int run_make_model(capmesh::Session& session, const MakeModelOptions& o) {
    if (o.list) {
        nlohmann::json catalog;
        try {
            catalog = nlohmann::json::parse(session.model_catalog_json(o.kernel));
        } catch (const capmesh::Error& e) {
            std::cerr << e.what() << "\n";
            return e.exit_code();
        }
        for (const auto& entry : catalog) {
            std::cout << entry["kind"].get<std::string>() << ": " << entry["description"].get<std::string>() << "\n   ";
            for (const auto& [name, value] : entry["parameters"].items()) std::cout << " --" << name << " " << value;
            std::cout << "\n";
        }
        return kExitOk;
    }
    if (o.kind.empty()) {
        std::cerr << "capmesh: make-model: name the kind of model (see capmesh make-model --list)\n";
        return kExitBadInput;
    }
    if (o.output.empty()) {
        std::cerr << "capmesh: make-model: give the output file with -o FILE\n";
        return kExitBadInput;
    }
    nlohmann::json params = nlohmann::json::object();
    for (size_t i = 0; i < o.params.size(); i += 2) {
        const std::string& flag = o.params[i];
        if (flag.rfind("--", 0) != 0 || flag.size() < 3) {
            std::cerr << "capmesh: make-model: expected --NAME VALUE, got '" << flag << "'\n";
            return kExitBadInput;
        }
        if (i + 1 >= o.params.size()) {
            std::cerr << "capmesh: make-model: " << flag << " needs a value\n";
            return kExitBadInput;
        }
        const std::string& text = o.params[i + 1];
        double value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
            std::cerr << "capmesh: make-model: " << flag << ": '" << text << "' is not a number\n";
            return kExitBadInput;
        }
        params[flag.substr(2)] = value;
    }
    std::string text;
    try {
        text = session.make_model_text(o.kind, params.dump(), o.kernel);
    } catch (const capmesh::Error& e) {
        std::cerr << e.what() << "\n";
        return e.exit_code();
    }
    write_file_atomically(o.output, text);
    std::cout << "wrote " << o.kind << " to " << o.output << "\n";
    return kExitOk;
}

}  // namespace capmesh::host
