// The C ABI of the NURBS kernel (org.capmesh.nurbs): a thin wrapper that maps
// every slot onto the C++ model and catches every exception at the boundary.
#include "nurbs_abi.h"

#include "abi_support.h"
#include "adjacency.h"
#include "model_io.h"
#include "primitives.h"

#include <capmesh/capmesh.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <set>
#include <string>

using namespace capmesh::nurbs;

struct capmesh_model {
    Model m;
    std::vector<std::vector<int>> vertex_edges;  // upward adjacency, built once
};

namespace {

namespace ks = capmesh::kernel_support;
using ks::fail;

// Model errors are bad input; the rest as every kernel maps them.
capmesh_status translate(std::exception_ptr error) noexcept {
    try {
        std::rethrow_exception(error);
    } catch (const ModelError& e) {
        return fail(CAPMESH_BAD_INPUT, e.what());
    } catch (...) {
        return ks::standard_failure(std::current_exception());
    }
}

template <class F>
capmesh_status guarded(F&& body) noexcept {
    return ks::guarded(std::forward<F>(body), translate);
}

size_t count_of(const Model& m, capmesh_kind kind) {
    switch (kind) {
        case CAPMESH_VERTEX: return m.vertices.size();
        case CAPMESH_EDGE: return m.edges.size();
        case CAPMESH_FACE: return m.faces.size();
        case CAPMESH_REGION: return m.regions.size();
        case CAPMESH_COEDGE: return m.coedges.size();
        case CAPMESH_LOOP: return m.loops.size();
        case CAPMESH_SHELL: return m.shells.size();
        case CAPMESH_MODEL: return 1;
        default: return 0;
    }
}

bool valid_index(const Model& m, capmesh_kind kind, int32_t index) {
    return kind >= 0 && kind < CAPMESH_KIND_COUNT && index >= 0 && static_cast<size_t>(index) < count_of(m, kind);
}

#define CHECK_INDEX(model, kind, index, what) \
    if (!valid_index((model)->m, kind, index)) return ks::no_such(what, index, count_of((model)->m, kind));

void copy3(const Vec3& v, double out[3]) {
    out[0] = v[0];
    out[1] = v[1];
    out[2] = v[2];
}

capmesh_status load(const std::string& text, const std::string& source, const char* options, capmesh_model** out) {
    if (options && *options) {
        const auto opts = nlohmann::json::parse(options, nullptr, false);
        if (opts.is_discarded() || !opts.is_object())
            return fail(CAPMESH_BAD_INPUT, source + ": kernel options are not a JSON object");
        if (!opts.empty())
            return fail(CAPMESH_BAD_INPUT, source + ": the nurbs kernel has no option '" + opts.begin().key() + "'");
    }
    auto model = std::make_unique<capmesh_model>();
    model->m = text.empty() && source != "<memory>" ? read_model_file(source) : read_model(text, source);
    model->vertex_edges.resize(model->m.vertices.size());
    for (size_t e = 0; e < model->m.edges.size(); ++e) {
        const Edge& edge = model->m.edges[e];
        model->vertex_edges[static_cast<size_t>(edge.v0)].push_back(static_cast<int>(e));
        if (edge.v1 != edge.v0) model->vertex_edges[static_cast<size_t>(edge.v1)].push_back(static_cast<int>(e));
    }
    *out = model.release();
    return CAPMESH_OK;
}

capmesh_status nurbs_load_file(const char* path, const char* options, capmesh_model** out) {
    return guarded([&]() -> capmesh_status {
        if (!path || !out) return fail(CAPMESH_BAD_INPUT, "load_file needs a path and an output");
        return load("", path, options, out);
    });
}

capmesh_status nurbs_load_memory(const char* data, size_t size, const char* name, const char* options,
                                 capmesh_model** out) {
    return guarded([&]() -> capmesh_status {
        if (!data || !out) return fail(CAPMESH_BAD_INPUT, "load_memory needs data and an output");
        return load(std::string(data, size), name ? name : "<memory>", options, out);
    });
}

void nurbs_release(capmesh_model* model) { delete model; }

const char* nurbs_last_error() { return ks::last_error_text().c_str(); }

capmesh_status nurbs_count(const capmesh_model* model, capmesh_kind kind, int32_t* out) {
    if (kind < 0 || kind >= CAPMESH_KIND_COUNT) return fail(CAPMESH_BAD_INPUT, "unknown entity kind");
    *out = static_cast<int32_t>(count_of(model->m, kind));
    return CAPMESH_OK;
}

// Entities one step below or above, in the contract's order.
std::vector<int> step(const capmesh_model* model, capmesh_kind from, int index, capmesh_kind to) {
    const Model& m = model->m;
    const auto i = static_cast<size_t>(index);
    switch (from * 16 + to) {
        case CAPMESH_REGION * 16 + CAPMESH_SHELL: return m.regions[i].shells;
        case CAPMESH_SHELL * 16 + CAPMESH_FACE: return m.shells[i].faces;
        case CAPMESH_FACE * 16 + CAPMESH_LOOP: return m.faces[i].loops;
        case CAPMESH_LOOP * 16 + CAPMESH_COEDGE: return m.loops[i].coedges;
        case CAPMESH_COEDGE * 16 + CAPMESH_EDGE: return {m.coedges[i].edge};
        case CAPMESH_EDGE * 16 + CAPMESH_VERTEX:
            return m.edges[i].v0 == m.edges[i].v1 ? std::vector<int>{m.edges[i].v0}
                                                  : std::vector<int>{m.edges[i].v0, m.edges[i].v1};
        case CAPMESH_SHELL * 16 + CAPMESH_REGION:
            return m.shells[i].region >= 0 ? std::vector<int>{m.shells[i].region} : std::vector<int>{};
        case CAPMESH_FACE * 16 + CAPMESH_SHELL:
            return m.faces[i].shell >= 0 ? std::vector<int>{m.faces[i].shell} : std::vector<int>{};
        case CAPMESH_LOOP * 16 + CAPMESH_FACE: return {m.loops[i].face};
        case CAPMESH_COEDGE * 16 + CAPMESH_LOOP: return {m.coedges[i].loop};
        case CAPMESH_EDGE * 16 + CAPMESH_COEDGE: return m.edges[i].coedges;
        case CAPMESH_VERTEX * 16 + CAPMESH_EDGE: return model->vertex_edges[i];
        default: return {};
    }
}

capmesh_status nurbs_adjacent(const capmesh_model* model, capmesh_entity e, capmesh_kind kind, int32_t* out,
                              size_t capacity, size_t* total) {
    return guarded([&]() -> capmesh_status {
        if (!valid_index(model->m, e.kind, e.index) || kind < 0 || kind >= CAPMESH_KIND_COUNT || kind == CAPMESH_MODEL)
            return fail(CAPMESH_BAD_INPUT, "adjacent: invalid entity or kind");
        const std::vector<int> current = capmesh::kernel_support::compose_adjacency(
            e, kind, [&](capmesh_kind a, int i, capmesh_kind b) { return step(model, a, i, b); },
            [&](capmesh_kind k) { return count_of(model->m, k); });
        *total = current.size();
        for (size_t i = 0; i < current.size() && i < capacity; ++i) out[i] = current[i];
        return CAPMESH_OK;
    });
}

capmesh_status nurbs_model_info(const capmesh_model* model, capmesh_model_info* info) {
    const Model& m = model->m;
    info->length_unit_m = m.length_unit_m;
    info->tolerance = m.tolerance;
    info->file_unit = "";
    double box[6] = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (const auto& f : m.faces) {
        double b[6];
        f.surface.control_box(b);
        for (int c = 0; c < 3; ++c) {
            box[c] = std::min(box[c], b[c]);
            box[c + 3] = std::max(box[c + 3], b[c + 3]);
        }
    }
    for (const auto& v : m.vertices)
        for (int c = 0; c < 3; ++c) {
            box[c] = std::min(box[c], v.p[static_cast<size_t>(c)]);
            box[c + 3] = std::max(box[c + 3], v.p[static_cast<size_t>(c)]);
        }
    std::memcpy(info->bbox, box, sizeof box);
    return CAPMESH_OK;
}

capmesh_status nurbs_face_info(const capmesh_model* model, int32_t face, capmesh_face_info* info) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    const Face& f = model->m.faces[static_cast<size_t>(face)];
    info->surface = CAPMESH_GEOM_BSPLINE;
    info->sense = f.sense;
    info->u_range[0] = f.box.u0;
    info->u_range[1] = f.box.u1;
    info->v_range[0] = f.box.v0;
    info->v_range[1] = f.box.v1;
    info->periodic_u = f.closed_u;
    info->periodic_v = f.closed_v;
    info->period_u = f.closed_u ? f.surface.u_knots().period() : 0;
    info->period_v = f.closed_v ? f.surface.v_knots().period() : 0;
    info->tolerance = model->m.tolerance;
    return CAPMESH_OK;
}

capmesh_status nurbs_edge_info(const capmesh_model* model, int32_t edge, capmesh_edge_info* info) {
    CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
    const Edge& e = model->m.edges[static_cast<size_t>(edge)];
    info->curve = e.curve && !e.degenerate ? CAPMESH_GEOM_BSPLINE : CAPMESH_GEOM_NONE;
    info->t_range[0] = e.t0;
    info->t_range[1] = e.t1;
    info->degenerate = e.degenerate;
    info->closed = e.v0 == e.v1;
    info->start_vertex = e.v0;
    info->end_vertex = e.v1;
    info->tolerance = model->m.tolerance;
    return CAPMESH_OK;
}

capmesh_status nurbs_coedge_info(const capmesh_model* model, int32_t coedge, capmesh_coedge_info* info) {
    CHECK_INDEX(model, CAPMESH_COEDGE, coedge, "coedge");
    const Coedge& c = model->m.coedges[static_cast<size_t>(coedge)];
    info->edge = c.edge;
    info->loop = c.loop;
    info->face = c.face;
    info->sense = c.sense;
    info->seam_partner = c.seam_partner;
    return CAPMESH_OK;
}

capmesh_status nurbs_eval_vertex(const capmesh_model* model, int32_t vertex, double p[3]) {
    CHECK_INDEX(model, CAPMESH_VERTEX, vertex, "vertex");
    copy3(model->m.vertices[static_cast<size_t>(vertex)].p, p);
    return CAPMESH_OK;
}

capmesh_status nurbs_eval_edge(const capmesh_model* model, int32_t edge, double t, int32_t order,
                               capmesh_curve_eval* out) {
    CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
    if (!std::isfinite(t)) return fail(CAPMESH_BAD_INPUT, "eval_edge: t is not finite");
    const Edge& e = model->m.edges[static_cast<size_t>(edge)];
    const capmesh_status status = (t < e.t0 || t > e.t1) ? CAPMESH_DEGRADED : CAPMESH_OK;
    t = std::clamp(t, e.t0, e.t1);
    if (!e.curve || e.degenerate) {
        copy3(model->m.vertices[static_cast<size_t>(e.v0)].p, out->p);
        if (order >= 1) out->d1[0] = out->d1[1] = out->d1[2] = 0;
        if (order >= 2) out->d2[0] = out->d2[1] = out->d2[2] = 0;
        return status;
    }
    const auto d = e.curve->evaluate(t, std::clamp(order, 0, 2));
    copy3(d.p, out->p);
    if (order >= 1) copy3(d.d1, out->d1);
    if (order >= 2) copy3(d.d2, out->d2);
    return status;
}

// Brings uv into the surface's domain: wrapped where the face is closed,
// clamped elsewhere. Returns false if it had to clamp.
bool to_domain(const Face& f, double& u, double& v) {
    const KnotVector &ku = f.surface.u_knots(), &kv = f.surface.v_knots();
    bool inside = true;
    auto fix = [&](double& x, const KnotVector& k, bool closed) {
        const double a = k.start(), b = k.end();
        if (x >= a && x <= b) return;
        if (closed) {
            x = a + std::fmod(x - a, b - a);
            if (x < a) x += b - a;
        } else {
            x = std::clamp(x, a, b);
            inside = false;
        }
    };
    fix(u, ku, f.closed_u);
    fix(v, kv, f.closed_v);
    return inside;
}

capmesh_status nurbs_eval_face(const capmesh_model* model, int32_t face, const double uv[2], int32_t order,
                               capmesh_surface_eval* out) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) return fail(CAPMESH_BAD_INPUT, "eval_face: uv is not finite");
    const Face& f = model->m.faces[static_cast<size_t>(face)];
    double u = uv[0], v = uv[1];
    const bool inside = to_domain(f, u, v);
    const SurfaceDerivatives d = f.surface.evaluate(u, v, std::clamp(order, 0, 2));
    copy3(d.p, out->p);
    if (order >= 1) {
        copy3(d.du, out->du);
        copy3(d.dv, out->dv);
    }
    if (order >= 2) {
        copy3(d.duu, out->duu);
        copy3(d.duv, out->duv);
        copy3(d.dvv, out->dvv);
    }
    return inside ? CAPMESH_OK : CAPMESH_DEGRADED;
}

capmesh_status nurbs_eval_pcurve(const capmesh_model* model, int32_t coedge, double t, int32_t order,
                                 capmesh_pcurve_eval* out) {
    CHECK_INDEX(model, CAPMESH_COEDGE, coedge, "coedge");
    if (!std::isfinite(t)) return fail(CAPMESH_BAD_INPUT, "eval_pcurve: t is not finite");
    const Coedge& c = model->m.coedges[static_cast<size_t>(coedge)];
    const Edge& e = model->m.edges[static_cast<size_t>(c.edge)];
    const capmesh_status status = (t < e.t0 || t > e.t1) ? CAPMESH_DEGRADED : CAPMESH_OK;
    const auto d = c.pcurve.evaluate(std::clamp(t, e.t0, e.t1), std::clamp(order, 0, 2));
    out->uv[0] = d.p[0];
    out->uv[1] = d.p[1];
    if (order >= 1) {
        out->d1[0] = d.d1[0];
        out->d1[1] = d.d1[1];
    }
    if (order >= 2) {
        out->d2[0] = d.d2[0];
        out->d2[1] = d.d2[1];
    }
    return status;
}

capmesh_status nurbs_face_normal(const capmesh_model* model, int32_t face, const double uv[2], double n[3]) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    const Face& f = model->m.faces[static_cast<size_t>(face)];
    double u = uv[0], v = uv[1];
    const bool inside = to_domain(f, u, v);
    const SurfaceDerivatives d = f.surface.evaluate(u, v, 1);
    ks::P3 n3;
    if (ks::regular_normal(d.du.v, d.dv.v, n3)) {
        copy3(normalized(Vec3{n3}) * f.sense, n);
        return inside ? CAPMESH_OK : CAPMESH_DEGRADED;
    }
    // Singular point: the limit of the normals around it.
    const KnotVector &ku = f.surface.u_knots(), &kv = f.surface.v_knots();
    const double box[4] = {ku.start(), ku.end(), kv.start(), kv.end()};
    auto tangents = [&](double uu, double vv, ks::P3& du, ks::P3& dv) {
        const SurfaceDerivatives q = f.surface.evaluate(uu, vv, 1);
        du = q.du.v;
        dv = q.dv.v;
    };
    if (ks::ring_normal(tangents, u, v, box, n3)) {
        copy3(Vec3{n3} * f.sense, n);
        return CAPMESH_DEGRADED;
    }
    return fail(CAPMESH_FAILURE, "face_normal: no tangent plane near this point");
}

capmesh_status nurbs_project_face(const capmesh_model* model, int32_t face, const double p[3], const double* seed,
                                  capmesh_face_projection* out) {
    return guarded([&]() -> capmesh_status {
        CHECK_INDEX(model, CAPMESH_FACE, face, "face");
        const Vec3 q{{p[0], p[1], p[2]}};
        if (!is_finite(q)) return fail(CAPMESH_BAD_INPUT, "project_face: the point is not finite");
        const Face& f = model->m.faces[static_cast<size_t>(face)];
        ParamBox box = f.box;
        box.closed_u = f.closed_u;
        box.closed_v = f.closed_v;
        double s[2];
        if (seed) {
            s[0] = seed[0];
            s[1] = seed[1];
        }
        const SurfaceProjection r = project_to_surface(f.surface, q, seed ? s : nullptr, box);
        out->uv[0] = r.u;
        out->uv[1] = r.v;
        copy3(r.p, out->p);
        out->distance = r.distance;
        return CAPMESH_OK;
    });
}

capmesh_status nurbs_project_face_near(const capmesh_model* model, int32_t face, const double p[3],
                                       const double seed[2], capmesh_face_projection* out) {
    return guarded([&]() -> capmesh_status {
        CHECK_INDEX(model, CAPMESH_FACE, face, "face");
        const Vec3 q{{p[0], p[1], p[2]}};
        if (!is_finite(q) || !seed || !std::isfinite(seed[0]) || !std::isfinite(seed[1]))
            return fail(CAPMESH_BAD_INPUT, "project_face_near: the point or the seed is not finite");
        const Face& f = model->m.faces[static_cast<size_t>(face)];
        ParamBox box = f.box;
        box.closed_u = f.closed_u;
        box.closed_v = f.closed_v;
        const SurfaceProjection r = project_near_seed(f.surface, q, seed, box);
        out->uv[0] = r.u;
        out->uv[1] = r.v;
        copy3(r.p, out->p);
        out->distance = r.distance;
        return CAPMESH_OK;
    });
}

const capmesh_kernel_local_projection k_local_projection = {sizeof(capmesh_kernel_local_projection),
                                                            nurbs_project_face_near};

capmesh_status nurbs_project_edge(const capmesh_model* model, int32_t edge, const double p[3], const double* seed,
                                  double* t, double closest[3], double* dist) {
    return guarded([&]() -> capmesh_status {
        CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
        const Edge& e = model->m.edges[static_cast<size_t>(edge)];
        const Vec3 q{{p[0], p[1], p[2]}};
        if (!is_finite(q)) return fail(CAPMESH_BAD_INPUT, "project_edge: the point is not finite");
        if (!e.curve || e.degenerate) {
            *t = seed ? std::clamp(*seed, e.t0, e.t1) : e.t0;
            const Vec3& v = model->m.vertices[static_cast<size_t>(e.v0)].p;
            copy3(v, closest);
            *dist = distance(v, q);
            return CAPMESH_OK;
        }
        const CurveProjection r = project_to_curve(*e.curve, q, seed, e.t0, e.t1);
        *t = r.t;
        copy3(r.p, closest);
        *dist = r.distance;
        return CAPMESH_OK;
    });
}

capmesh_status nurbs_face_curvature(const capmesh_model* model, int32_t face, const double uv[2],
                                    capmesh_curvature* out) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    const Face& f = model->m.faces[static_cast<size_t>(face)];
    double u = uv[0], v = uv[1];
    to_domain(f, u, v);
    const SurfaceDerivatives d = f.surface.evaluate(u, v, 2);
    const auto pc = ks::principal_curvatures({d.p.v, d.du.v, d.dv.v, d.duu.v, d.duv.v, d.dvv.v});
    ks::write_curvature(pc, f.sense, out);
    return pc.valid ? CAPMESH_OK : CAPMESH_DEGRADED;
}

capmesh_status nurbs_edge_curvature(const capmesh_model* model, int32_t edge, double t, double* k) {
    CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
    const Edge& e = model->m.edges[static_cast<size_t>(edge)];
    *k = (!e.curve || e.degenerate) ? 0 : curvature(e.curve->evaluate(std::clamp(t, e.t0, e.t1), 2));
    return CAPMESH_OK;
}

capmesh_status nurbs_bounding_box(const capmesh_model* model, capmesh_entity e, double box[6]) {
    if (!valid_index(model->m, e.kind, e.index)) return fail(CAPMESH_BAD_INPUT, "bounding_box: no such entity");
    const Model& m = model->m;
    auto from_points = [&](const std::vector<Vec3>& pts) {
        for (int c = 0; c < 3; ++c) {
            box[c] = 1e300;
            box[c + 3] = -1e300;
        }
        for (const auto& p : pts)
            for (int c = 0; c < 3; ++c) {
                box[c] = std::min(box[c], p[static_cast<size_t>(c)]);
                box[c + 3] = std::max(box[c + 3], p[static_cast<size_t>(c)]);
            }
    };
    switch (e.kind) {
        case CAPMESH_VERTEX: from_points({m.vertices[static_cast<size_t>(e.index)].p}); break;
        case CAPMESH_EDGE: {
            const Edge& edge = m.edges[static_cast<size_t>(e.index)];
            if (edge.curve) from_points(edge.curve->poles());  // convex hull property
            else from_points({m.vertices[static_cast<size_t>(edge.v0)].p});
            break;
        }
        case CAPMESH_COEDGE: return nurbs_bounding_box(model, {CAPMESH_EDGE, m.coedges[static_cast<size_t>(e.index)].edge}, box);
        case CAPMESH_LOOP:
        case CAPMESH_FACE: {
            const int f = e.kind == CAPMESH_FACE ? e.index : m.loops[static_cast<size_t>(e.index)].face;
            m.faces[static_cast<size_t>(f)].surface.control_box(box);
            break;
        }
        default: {
            capmesh_model_info info{};
            info.struct_size = sizeof info;
            nurbs_model_info(model, &info);
            std::memcpy(box, info.bbox, sizeof info.bbox);
        }
    }
    return CAPMESH_OK;
}

capmesh_status nurbs_tolerance(const capmesh_model* model, capmesh_entity e, double* out) {
    if (!valid_index(model->m, e.kind, e.index)) return fail(CAPMESH_BAD_INPUT, "tolerance: no such entity");
    *out = model->m.tolerance;
    return CAPMESH_OK;
}

capmesh_status nurbs_entity_name(const capmesh_model* model, capmesh_entity e, char* buffer, size_t capacity) {
    if (!valid_index(model->m, e.kind, e.index)) return fail(CAPMESH_BAD_INPUT, "entity_name: no such entity");
    const Model& m = model->m;
    const auto i = static_cast<size_t>(e.index);
    const std::string* name = e.kind == CAPMESH_VERTEX ? &m.vertices[i].name
                              : e.kind == CAPMESH_EDGE ? &m.edges[i].name
                              : e.kind == CAPMESH_FACE ? &m.faces[i].name
                                                       : nullptr;
    if (!name || name->empty()) return fail(CAPMESH_UNSUPPORTED, "the entity has no name");
    if (capacity == 0) return CAPMESH_OK;
    const size_t n = std::min(capacity - 1, name->size());
    std::memcpy(buffer, name->data(), n);
    buffer[n] = '\0';
    return CAPMESH_OK;
}

// ---- extension: singularities -------------------------------------------------

capmesh_status nurbs_face_singularities(const capmesh_model* model, int32_t face, capmesh_singularity* out,
                                        size_t capacity, size_t* total) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    const auto& list = model->m.faces[static_cast<size_t>(face)].singularities;
    *total = list.size();
    for (size_t i = 0; i < list.size() && i < capacity; ++i) {
        const Singularity& s = list[i];
        capmesh_singularity& o = out[i];
        o.kind = s.kind;
        o.face = s.face;
        o.edge = s.edge;
        o.side = s.side;
        o.uv[0] = s.uv[0];
        o.uv[1] = s.uv[1];
        o.uv_end[0] = s.uv_end[0];
        o.uv_end[1] = s.uv_end[1];
        copy3(s.p, o.p);
    }
    return CAPMESH_OK;
}

const capmesh_kernel_singularities k_singularities = {sizeof(capmesh_kernel_singularities), nurbs_face_singularities};

// ---- extension: model factory (primitives) ---------------------------------

const char* factory_catalog() {
    static const std::string text = [] {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& p : primitive_catalog()) {
            nlohmann::json params = nlohmann::json::object();
            for (const auto& [name, value] : p.parameters) params[name] = value;
            list.push_back({{"kind", p.kind}, {"description", p.description}, {"parameters", params}});
        }
        return list.dump();
    }();
    return text.c_str();
}

capmesh_status factory_make(const char* kind, const char* params_json, const char** text, size_t* size) {
    return guarded([&]() -> capmesh_status {
        thread_local std::string result;
        nlohmann::json params;
        if (params_json && *params_json) {
            params = nlohmann::json::parse(params_json, nullptr, false);
            if (params.is_discarded()) return fail(CAPMESH_BAD_INPUT, "the primitive's parameters are not valid JSON");
        }
        result = write_model(make_primitive(kind ? kind : "", params)).dump(1);
        *text = result.c_str();
        *size = result.size();
        return CAPMESH_OK;
    });
}

const capmesh_kernel_model_factory k_factory = {sizeof(capmesh_kernel_model_factory), factory_catalog, factory_make};

const void* nurbs_get_extension(const char* id) {
    if (!id) return nullptr;
    if (std::strcmp(id, CAPMESH_EXT_SINGULARITIES) == 0) return &k_singularities;
    if (std::strcmp(id, CAPMESH_EXT_MODEL_FACTORY) == 0) return &k_factory;
    if (std::strcmp(id, CAPMESH_EXT_LOCAL_PROJECTION) == 0) return &k_local_projection;
    return nullptr;
}

const char* const k_extensions[] = {"json", nullptr};

capmesh_kernel make_kernel() {
    capmesh_kernel k{};
    k.struct_size = sizeof(capmesh_kernel);
    k.thread_safety = CAPMESH_THREAD_CONCURRENT_QUERIES;  // every query is const on immutable data
    k.file_extensions = k_extensions;
    k.load_file = nurbs_load_file;
    k.load_memory = nurbs_load_memory;
    k.release_model = nurbs_release;
    k.last_error = nurbs_last_error;
    k.count = nurbs_count;
    k.adjacent = nurbs_adjacent;
    k.model_info = nurbs_model_info;
    k.face_info = nurbs_face_info;
    k.edge_info = nurbs_edge_info;
    k.coedge_info = nurbs_coedge_info;
    k.eval_vertex = nurbs_eval_vertex;
    k.eval_edge = nurbs_eval_edge;
    k.eval_face = nurbs_eval_face;
    k.eval_pcurve = nurbs_eval_pcurve;
    k.face_normal = nurbs_face_normal;
    k.project_face = nurbs_project_face;
    k.project_edge = nurbs_project_edge;
    k.face_curvature = nurbs_face_curvature;
    k.edge_curvature = nurbs_edge_curvature;
    k.bounding_box = nurbs_bounding_box;
    k.tolerance = nurbs_tolerance;
    k.entity_name = nurbs_entity_name;
    k.get_extension = nurbs_get_extension;
    return k;
}

const capmesh_kernel k_kernel = make_kernel();

capmesh_status nurbs_init(const capmesh_host*, char*, size_t) { return CAPMESH_OK; }
void nurbs_deinit() {}
const void* nurbs_get_interface(const char* id) {
    return id && std::strcmp(id, CAPMESH_KERNEL_INTERFACE) == 0 ? &k_kernel : nullptr;
}

const capmesh_plugin_descriptor k_descriptor = {
    sizeof(capmesh_plugin_descriptor),
    "org.capmesh.nurbs",
    "nurbs",
    "0.1.0",
    "Analytic rational B-spline kernel with singular primitives",
    CAPMESH_PLUGIN_KERNEL,
    CAPMESH_CAP_KERNEL_LOAD_FILE | CAPMESH_CAP_KERNEL_LOAD_MEMORY | CAPMESH_CAP_KERNEL_SECOND_DERIV |
        CAPMESH_CAP_KERNEL_SEEDED_PROJECT | CAPMESH_CAP_KERNEL_CURVATURE | CAPMESH_CAP_KERNEL_SINGULARITIES |
        CAPMESH_CAP_KERNEL_REGIONS,
};

const capmesh_plugin k_plugin = {
    sizeof(capmesh_plugin), {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR}, &k_descriptor, nurbs_init, nurbs_deinit,
    nurbs_get_interface,
};

}  // namespace

const capmesh_plugin* capmesh::nurbs::nurbs_plugin() { return &k_plugin; }

const capmesh_kernel* capmesh::nurbs::nurbs_kernel() { return &k_kernel; }
