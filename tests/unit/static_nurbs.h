// The NURBS kernel linked into the test (kernels/nurbs/src/nurbs_abi.h): a
// model loaded through its C table, with no plugin registry and no dlopen,
// for the unit tests of the mesher and the geometry library.
#pragma once

#include "nurbs_abi.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace capmesh::test {

class NurbsModel {
public:
    explicit NurbsModel(const std::filesystem::path& file) : kernel_(capmesh::nurbs::nurbs_kernel()) {
        const capmesh_status s = kernel_->load_file(file.string().c_str(), "", &model_);
        if (!CAPMESH_SUCCEEDED(s) || !model_) FAIL(file.string() << ": " << kernel_->last_error());
    }
    // A model written as text (nurbs::write_model(...).dump()).
    struct Text {
        std::string json;
    };
    explicit NurbsModel(const Text& text) : kernel_(capmesh::nurbs::nurbs_kernel()) {
        const capmesh_status s = kernel_->load_memory(text.json.data(), text.json.size(), "model", nullptr, &model_);
        if (!CAPMESH_SUCCEEDED(s) || !model_) FAIL("the model text: " << kernel_->last_error());
    }
    ~NurbsModel() { kernel_->release_model(model_); }
    NurbsModel(const NurbsModel&) = delete;
    NurbsModel& operator=(const NurbsModel&) = delete;

    const capmesh_kernel& k() const { return *kernel_; }
    capmesh_model* model() const { return model_; }

private:
    const capmesh_kernel* kernel_;
    capmesh_model* model_ = nullptr;
};

inline std::unique_ptr<NurbsModel> load_nurbs(const std::filesystem::path& file) {
    return std::make_unique<NurbsModel>(file);
}

// One of examples/models/*.json, by name ("fighter" or "fighter.json").
inline std::unique_ptr<NurbsModel> load_example(std::string name) {
    if (std::filesystem::path(name).extension() != ".json") name += ".json";
    return load_nurbs(std::filesystem::path(CAPMESH_SOURCE_DIR) / "examples/models" / name);
}

}  // namespace capmesh::test
