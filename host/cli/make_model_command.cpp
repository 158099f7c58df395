#include "make_model_command.h"

#include "atomic_file.h"
#include "exit_codes.h"
#include "model_factory.h"

#include <capmesh/ext/model_factory.h>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <iostream>

namespace capmesh::host {

int run_make_model(const PluginRegistry& registry, const MakeModelOptions& o) {
    const capmesh_kernel_model_factory* factory = nullptr;
    try {
        factory = &model_factory(registry, o.kernel);
    } catch (const LoadError& e) {
        std::cerr << "capmesh: " << e.what() << "\n";
        return e.exit_code;
    }
    if (o.list) {
        const auto catalog = nlohmann::json::parse(factory->catalog());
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
        text = make_model_text(registry, o.kernel, o.kind, params.dump());
    } catch (const LoadError& e) {
        std::cerr << "capmesh: " << e.what() << "\n";
        return e.exit_code;
    }
    write_file_atomically(o.output, text);
    std::cout << "wrote " << o.kind << " to " << o.output << "\n";
    return kExitOk;
}

}  // namespace capmesh::host
