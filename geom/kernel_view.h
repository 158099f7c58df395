// A thin C++ view of a loaded model through the kernel C ABI, used by the
// mesher and by the host: sized
// out-structs, vectors instead of (buffer, capacity) pairs, and names for
// enums. Every call returns what the kernel said; nothing is cached.
#pragma once

#include <capmesh/capmesh.h>

#include <string>
#include <vector>

namespace capmesh {

template <class T>
T sized() {
    T value{};
    value.struct_size = sizeof(T);
    return value;
}

class KernelView {
public:
    KernelView(const capmesh_kernel& k, const capmesh_model* m) : k_(k), m_(m) {
        const auto* ext = k.get_extension ? static_cast<const capmesh_kernel_local_projection*>(
                                                k.get_extension(CAPMESH_EXT_LOCAL_PROJECTION))
                                          : nullptr;
        if (ext && ext->struct_size >= sizeof(capmesh_kernel_local_projection) && ext->project_face_near) local_ = ext;
    }

    const capmesh_kernel& kernel() const { return k_; }
    const capmesh_model* model() const { return m_; }

    int count(capmesh_kind kind) const {
        int32_t n = 0;
        return k_.count(m_, kind, &n) == CAPMESH_OK ? n : 0;
    }
    std::vector<int32_t> adjacent(capmesh_kind from, int32_t index, capmesh_kind to) const {
        size_t total = 0;
        if (k_.adjacent(m_, {from, index}, to, nullptr, 0, &total) != CAPMESH_OK) return {};
        std::vector<int32_t> out(total);
        if (total && k_.adjacent(m_, {from, index}, to, out.data(), out.size(), &total) != CAPMESH_OK) return {};
        out.resize(std::min(out.size(), total));
        return out;
    }
    capmesh_face_info face(int32_t f) const {
        auto info = sized<capmesh_face_info>();
        k_.face_info(m_, f, &info);
        return info;
    }
    capmesh_edge_info edge(int32_t e) const {
        auto info = sized<capmesh_edge_info>();
        k_.edge_info(m_, e, &info);
        return info;
    }
    capmesh_coedge_info coedge(int32_t c) const {
        auto info = sized<capmesh_coedge_info>();
        k_.coedge_info(m_, c, &info);
        return info;
    }
    capmesh_model_info info() const {
        auto info = sized<capmesh_model_info>();
        k_.model_info(m_, &info);
        return info;
    }
    // The length of the model's bounding-box diagonal.
    double diagonal() const;
    std::string name(capmesh_kind kind, int32_t index) const {
        if (!k_.entity_name) return {};
        char buffer[256] = "";
        return k_.entity_name(m_, {kind, index}, buffer, sizeof buffer) == CAPMESH_OK ? buffer : "";
    }
    // The foot point of p near `seed` (a point the mesher just placed beside
    // a known surface point): the kernel's local projection when it has one,
    // else its global project_face.
    capmesh_status project_near(int32_t face, const double p[3], const double seed[2], capmesh_face_projection* out) const {
        return local_ ? local_->project_face_near(m_, face, p, seed, out) : k_.project_face(m_, face, p, seed, out);
    }

    // Null when the kernel does not report singularities.
    const capmesh_kernel_singularities* singularities() const {
        return static_cast<const capmesh_kernel_singularities*>(k_.get_extension(CAPMESH_EXT_SINGULARITIES));
    }
    std::vector<capmesh_singularity> face_singularities(int32_t face) const {
        const auto* ext = singularities();
        if (!ext) return {};
        size_t total = 0;
        if (ext->face_singularities(m_, face, nullptr, 0, &total) != CAPMESH_OK) return {};
        std::vector<capmesh_singularity> out(total);
        if (total) ext->face_singularities(m_, face, out.data(), out.size(), &total);
        return out;
    }

private:
    const capmesh_kernel& k_;
    const capmesh_kernel_local_projection* local_ = nullptr;
    const capmesh_model* m_;
};

const char* geometry_type_name(capmesh_geometry_type t);
const char* singularity_kind_name(capmesh_singularity_kind k);
const char* side_name(int32_t side);

}  // namespace capmesh

namespace capmesh::geom {
using capmesh::KernelView;
}  // namespace capmesh::geom
