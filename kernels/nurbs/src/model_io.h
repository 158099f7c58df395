// Reading and writing NURBS models as JSON (schemas/nurbs-model.schema.json).
#pragma once

#include "model.h"

#include <nlohmann/json_fwd.hpp>

#include <stdexcept>
#include <string>

namespace capmesh::nurbs {

// A bad model file. what() is one line: "<source>: <JSON pointer>: <problem>",
// or "<source>: line L, column C: <problem>" when the text is not JSON.
class ModelError : public std::runtime_error {
public:
    ModelError(const std::string& source, const std::string& where, const std::string& what)
        : std::runtime_error(source + ": " + where + ": " + what), where_(where) {}
    const std::string& where() const { return where_; }

private:
    std::string where_;
};

// Parses, validates and finalizes a model. Throws ModelError.
Model read_model(const std::string& text, const std::string& source);
Model read_model_file(const std::string& path);

// The model as a JSON document of the same format (derived fields omitted).
nlohmann::json write_model(const Model& model);

}  // namespace capmesh::nurbs
