// A thin C++ view of a loaded model through the kernel C ABI, used by the
// mesher and by the host: sized
// out-structs, vectors instead of (buffer, capacity) pairs, and names for
// enums. Nothing is cached. Every kernel call's status is checked: the
// accessors throw KernelFailure when the kernel fails, so a caller meshing
// one face fails that face with the kernel's reason. A caller that has a way
// around a failure calls the slot through kernel() and tests its status.
#pragma once

#include <capmesh/capmesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace capmesh {

// A kernel call that failed where its caller cannot go on: what was asked
// (call and entity), the status and the kernel's last_error().
class KernelFailure : public std::runtime_error {
public:
    KernelFailure(const std::string& what, capmesh_status status) : std::runtime_error(what), status_(status) {}
    capmesh_status status() const { return status_; }

private:
    capmesh_status status_;
};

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
        check(k_.count(m_, kind, &n), "count", -1);
        return n;
    }
    std::vector<int32_t> adjacent(capmesh_kind from, int32_t index, capmesh_kind to) const {
        size_t total = 0;
        check(k_.adjacent(m_, {from, index}, to, nullptr, 0, &total), "adjacent", index);
        std::vector<int32_t> out(total);
        if (total) check(k_.adjacent(m_, {from, index}, to, out.data(), out.size(), &total), "adjacent", index);
        out.resize(std::min(out.size(), total));
        return out;
    }
    capmesh_face_info face(int32_t f) const {
        auto info = sized<capmesh_face_info>();
        check(k_.face_info(m_, f, &info), "face_info", f);
        return info;
    }
    capmesh_edge_info edge(int32_t e) const {
        auto info = sized<capmesh_edge_info>();
        check(k_.edge_info(m_, e, &info), "edge_info", e);
        return info;
    }
    capmesh_coedge_info coedge(int32_t c) const {
        auto info = sized<capmesh_coedge_info>();
        check(k_.coedge_info(m_, c, &info), "coedge_info", c);
        return info;
    }
    capmesh_model_info info() const {
        auto info = sized<capmesh_model_info>();
        check(k_.model_info(m_, &info), "model_info", -1);
        return info;
    }
    std::array<double, 3> vertex_point(int32_t v) const {
        std::array<double, 3> p{};
        check(k_.eval_vertex(m_, v, p.data()), "eval_vertex", v);
        return p;
    }
    capmesh_curve_eval edge_point(int32_t e, double t, int32_t order = 0) const {
        capmesh_curve_eval c{};
        check(k_.eval_edge(m_, e, t, order, &c), "eval_edge", e, t);
        return c;
    }
    capmesh_pcurve_eval pcurve_point(int32_t coedge, double t, int32_t order = 0) const {
        capmesh_pcurve_eval c{};
        check(k_.eval_pcurve(m_, coedge, t, order, &c), "eval_pcurve", coedge, t);
        return c;
    }
    capmesh_surface_eval face_point(int32_t f, const double uv[2], int32_t order = 0) const {
        capmesh_surface_eval s{};
        check(k_.eval_face(m_, f, uv, order, &s), "eval_face", f, uv[0], uv[1]);
        return s;
    }
    // The entity's tolerance; 0 (exact) when the kernel cannot say.
    double tolerance(capmesh_entity entity) const {
        double t = 0;
        return k_.tolerance(m_, entity, &t) == CAPMESH_OK && t >= 0 ? t : 0;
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
        return k_.get_extension ? static_cast<const capmesh_kernel_singularities*>(k_.get_extension(CAPMESH_EXT_SINGULARITIES))
                                : nullptr;
    }
    std::vector<capmesh_singularity> face_singularities(int32_t face) const {
        const auto* ext = singularities();
        if (!ext) return {};
        size_t total = 0;
        check(ext->face_singularities(m_, face, nullptr, 0, &total), "face_singularities", face);
        std::vector<capmesh_singularity> out(total);
        if (total) check(ext->face_singularities(m_, face, out.data(), out.size(), &total), "face_singularities", face);
        out.resize(std::min(out.size(), total));
        return out;
    }

private:
    // Throws KernelFailure unless `status` succeeded; `index` and `at` name
    // the entity and parameters asked about.
    void check(capmesh_status status, const char* call, int32_t index, double at = NAN, double at2 = NAN) const {
        if (!CAPMESH_SUCCEEDED(status)) fail(status, call, index, at, at2);
    }
    [[noreturn]] void fail(capmesh_status status, const char* call, int32_t index, double at, double at2) const;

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
