// The C ABI of the OpenCASCADE kernel (org.capmesh.occ): every slot maps onto
// OccModel, evaluates through this thread's adaptors, and catches every OCC
// and C++ exception at the boundary.
#include "abi_support.h"
#include "adjacency.h"
#include "curvature.h"
#include "occ_model.h"
#include "occ_reader.h"
#include "surface_descent.h"

#include <capmesh/capmesh.h>

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <BRepBndLib.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace capmesh::occ;
namespace ks = capmesh::kernel_support;

struct capmesh_model {
    capmesh_model(const ReadResult& r, bool native_bsplines)
        : m(r.shape, r.file_unit, r.length_unit_m, native_bsplines) {}
    OccModel m;
};

namespace {

using ks::fail;

// Bad files are bad input; OCC exceptions and a missing reader library are
// failures; the rest as every kernel maps them.
capmesh_status translate(std::exception_ptr error) noexcept {
    try {
        std::rethrow_exception(error);
    } catch (const ReadError& e) {
        return fail(CAPMESH_BAD_INPUT, e.what());
    } catch (const ReaderMissing& e) {
        return fail(CAPMESH_FAILURE, e.what());
    } catch (const Standard_Failure& e) {
        return fail(CAPMESH_FAILURE, std::string("OpenCASCADE: ") + e.DynamicType()->Name() + ": " + e.GetMessageString());
    } catch (...) {
        return ks::standard_failure(std::current_exception());
    }
}

template <class F>
capmesh_status guarded(F&& body) noexcept {
    return ks::guarded(std::forward<F>(body), translate);
}

size_t count_of(const OccModel& m, capmesh_kind kind) {
    switch (kind) {
        case CAPMESH_VERTEX: return static_cast<size_t>(m.vertex_map.Extent());
        case CAPMESH_EDGE: return m.edges.size();
        case CAPMESH_FACE: return m.faces.size();
        case CAPMESH_REGION: return m.region_shells.size();
        case CAPMESH_COEDGE: return m.coedges.size();
        case CAPMESH_LOOP: return m.loops.size();
        case CAPMESH_SHELL: return m.shell_faces.size();
        case CAPMESH_MODEL: return 1;
        default: return 0;
    }
}

bool valid(const OccModel& m, capmesh_kind kind, int32_t i) {
    return kind >= 0 && kind < CAPMESH_KIND_COUNT && i >= 0 && static_cast<size_t>(i) < count_of(m, kind);
}

#define CHECK_INDEX(model, kind, index, what) \
    if (!valid((model)->m, kind, index)) return ks::no_such(what, index, count_of((model)->m, kind));

void put(const gp_Pnt& p, double out[3]) {
    out[0] = p.X();
    out[1] = p.Y();
    out[2] = p.Z();
}
void put(const gp_Vec& v, double out[3]) {
    out[0] = v.X();
    out[1] = v.Y();
    out[2] = v.Z();
}

capmesh_status occ_load_file(const char* path, const char* options, capmesh_model** out) {
    return guarded([&]() -> capmesh_status {
        if (!path || !out) return fail(CAPMESH_BAD_INPUT, "load_file needs a path and an output");
        const ReadOptions o = parse_options(path, options);
        const ReadResult r = read_shape(path, o);
        *out = new capmesh_model(r, o.native_bsplines);
        return CAPMESH_OK;
    });
}

void occ_release(capmesh_model* m) { delete m; }
const char* occ_last_error() { return ks::last_error_text().c_str(); }

capmesh_status occ_count(const capmesh_model* model, capmesh_kind kind, int32_t* out) {
    if (kind < 0 || kind >= CAPMESH_KIND_COUNT) return fail(CAPMESH_BAD_INPUT, "unknown entity kind");
    *out = static_cast<int32_t>(count_of(model->m, kind));
    return CAPMESH_OK;
}

std::vector<int> step(const OccModel& m, capmesh_kind from, int index, capmesh_kind to) {
    const auto i = static_cast<size_t>(index);
    switch (from * 16 + to) {
        case CAPMESH_REGION * 16 + CAPMESH_SHELL: return m.region_shells[i];
        case CAPMESH_SHELL * 16 + CAPMESH_FACE: return m.shell_faces[i];
        case CAPMESH_FACE * 16 + CAPMESH_LOOP: return m.faces[i].loops;
        case CAPMESH_LOOP * 16 + CAPMESH_COEDGE: return m.loops[i].coedges;
        case CAPMESH_COEDGE * 16 + CAPMESH_EDGE: return {m.coedges[i].edge};
        case CAPMESH_EDGE * 16 + CAPMESH_VERTEX: {
            std::vector<int> v;
            if (m.edges[i].v0 >= 0) v.push_back(m.edges[i].v0);
            if (m.edges[i].v1 >= 0 && m.edges[i].v1 != m.edges[i].v0) v.push_back(m.edges[i].v1);
            return v;
        }
        case CAPMESH_SHELL * 16 + CAPMESH_REGION:
            return m.shell_region[i] >= 0 ? std::vector<int>{m.shell_region[i]} : std::vector<int>{};
        case CAPMESH_FACE * 16 + CAPMESH_SHELL:
            return m.faces[i].shell >= 0 ? std::vector<int>{m.faces[i].shell} : std::vector<int>{};
        case CAPMESH_LOOP * 16 + CAPMESH_FACE: return {m.loops[i].face};
        case CAPMESH_COEDGE * 16 + CAPMESH_LOOP: return {m.coedges[i].loop};
        case CAPMESH_EDGE * 16 + CAPMESH_COEDGE: return m.edges[i].coedges;
        case CAPMESH_VERTEX * 16 + CAPMESH_EDGE: return m.vertex_edges[i];
        default: return {};
    }
}

capmesh_status occ_adjacent(const capmesh_model* model, capmesh_entity e, capmesh_kind kind, int32_t* out,
                            size_t capacity, size_t* total) {
    return guarded([&]() -> capmesh_status {
        if (!valid(model->m, e.kind, e.index) || kind < 0 || kind >= CAPMESH_KIND_COUNT || kind == CAPMESH_MODEL)
            return fail(CAPMESH_BAD_INPUT, "adjacent: invalid entity or kind");
        const auto list = ks::compose_adjacency(
            e, kind, [&](capmesh_kind a, int i, capmesh_kind b) { return step(model->m, a, i, b); },
            [&](capmesh_kind k) { return count_of(model->m, k); });
        *total = list.size();
        for (size_t i = 0; i < list.size() && i < capacity; ++i) out[i] = list[i];
        return CAPMESH_OK;
    });
}

capmesh_status occ_model_info(const capmesh_model* model, capmesh_model_info* info) {
    info->length_unit_m = model->m.length_unit_m;
    info->tolerance = model->m.tolerance;
    std::memcpy(info->bbox, model->m.bbox, sizeof info->bbox);
    if (CAPMESH_HAS_SLOT(info, capmesh_model_info, file_unit)) info->file_unit = model->m.file_unit.c_str();
    return CAPMESH_OK;
}

capmesh_status occ_face_info(const capmesh_model* model, int32_t face, capmesh_face_info* info) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    const FaceRec& f = model->m.faces[static_cast<size_t>(face)];
    info->surface = f.type;
    info->sense = f.sense;
    info->u_range[0] = f.u0;
    info->u_range[1] = f.u1;
    info->v_range[0] = f.v0;
    info->v_range[1] = f.v1;
    info->periodic_u = f.periodic_u;
    info->periodic_v = f.periodic_v;
    info->period_u = f.period_u;
    info->period_v = f.period_v;
    info->tolerance = f.tolerance;
    return CAPMESH_OK;
}

capmesh_status occ_edge_info(const capmesh_model* model, int32_t edge, capmesh_edge_info* info) {
    CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
    const EdgeRec& e = model->m.edges[static_cast<size_t>(edge)];
    info->curve = e.type;
    info->t_range[0] = e.t0;
    info->t_range[1] = e.t1;
    info->degenerate = e.degenerate;
    info->closed = e.v0 == e.v1;
    info->start_vertex = e.v0;
    info->end_vertex = e.v1;
    info->tolerance = e.tolerance;
    return CAPMESH_OK;
}

capmesh_status occ_coedge_info(const capmesh_model* model, int32_t coedge, capmesh_coedge_info* info) {
    CHECK_INDEX(model, CAPMESH_COEDGE, coedge, "coedge");
    const CoedgeRec& c = model->m.coedges[static_cast<size_t>(coedge)];
    info->edge = c.edge;
    info->loop = c.loop;
    info->face = c.face;
    info->sense = c.sense;
    info->seam_partner = c.seam_partner;
    return CAPMESH_OK;
}

capmesh_status occ_eval_vertex(const capmesh_model* model, int32_t vertex, double p[3]) {
    CHECK_INDEX(model, CAPMESH_VERTEX, vertex, "vertex");
    return guarded([&]() -> capmesh_status {
        put(BRep_Tool::Pnt(TopoDS::Vertex(model->m.vertex_map(vertex + 1))), p);
        return CAPMESH_OK;
    });
}

capmesh_status occ_eval_edge(const capmesh_model* model, int32_t edge, double t, int32_t order, capmesh_curve_eval* out) {
    CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
    if (!std::isfinite(t)) return fail(CAPMESH_BAD_INPUT, "eval_edge: t is not finite");
    return guarded([&]() -> capmesh_status {
        const EdgeRec& e = model->m.edges[static_cast<size_t>(edge)];
        const capmesh_status status = (t < e.t0 || t > e.t1) ? CAPMESH_DEGRADED : CAPMESH_OK;
        t = std::clamp(t, e.t0, e.t1);
        if (e.degenerate || e.type == CAPMESH_GEOM_NONE) {
            occ_eval_vertex(model, e.v0, out->p);
            if (order >= 1) out->d1[0] = out->d1[1] = out->d1[2] = 0;
            if (order >= 2) out->d2[0] = out->d2[1] = out->d2[2] = 0;
            return status;
        }
        BRepAdaptor_Curve& c = model->m.cache().curve(edge);
        gp_Pnt p;
        gp_Vec d1, d2;
        if (order >= 2) c.D2(t, p, d1, d2);
        else if (order == 1) c.D1(t, p, d1);
        else c.D0(t, p);
        put(p, out->p);
        if (order >= 1) put(d1, out->d1);
        if (order >= 2) put(d2, out->d2);
        return status;
    });
}

// uv into the surface's domain: wrapped in periodic directions, clamped into
// the face's box elsewhere. False when it had to clamp.
bool to_domain(const FaceRec& f, double& u, double& v) {
    bool inside = true;
    auto fix = [&](double& x, double a, double b, bool periodic, double period) {
        if (x >= a && x <= b) return;
        if (periodic && period > 0) {
            x = a + std::fmod(x - a, period);
            if (x < a) x += period;
            if (x <= b) return;
        }
        x = std::clamp(x, a, b);
        inside = false;
    };
    fix(u, f.u0, f.u1, f.periodic_u, f.period_u);
    fix(v, f.v0, f.v1, f.periodic_v, f.period_v);
    return inside;
}

void put(const ks::P3& v, double out[3]) { std::copy(v.begin(), v.end(), out); }

capmesh_status occ_eval_face(const capmesh_model* model, int32_t face, const double uv[2], int32_t order,
                             capmesh_surface_eval* out) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) return fail(CAPMESH_BAD_INPUT, "eval_face: uv is not finite");
    return guarded([&]() -> capmesh_status {
        // Periodic directions wrap by themselves in OCC; others are evaluated
        // as they are (the surface extends past the trimmed face).
        FaceSurface& s = model->m.cache().surface(face);
        if (order <= 0) {
            put(s.point(uv[0], uv[1]), out->p);
            return CAPMESH_OK;
        }
        const ks::SurfacePoint2 d = order == 1 ? s.d1(uv[0], uv[1]) : s.d2(uv[0], uv[1]);
        put(d.p, out->p);
        put(d.du, out->du);
        put(d.dv, out->dv);
        if (order >= 2) {
            put(d.duu, out->duu);
            put(d.duv, out->duv);
            put(d.dvv, out->dvv);
        }
        return CAPMESH_OK;
    });
}

capmesh_status occ_project_face(const capmesh_model* model, int32_t face, const double p[3], const double* seed,
                                capmesh_face_projection* out);

// The uv of the edge's point at t on the face, projected from the file's
// pcurve's uv there (which keeps the seam side), and d(uv)/dt from the chain
// rule: the surface's tangents times d(uv)/dt are C'(t), in least squares.
// The second derivative by differences of the first.
capmesh_status reprojected_pcurve(const capmesh_model* model, const CoedgeRec& co, Geom2dAdaptor_Curve& pc, double t,
                                  int32_t order, capmesh_pcurve_eval* out, capmesh_status status) {
    ThreadCache& cache = model->m.cache();
    FaceSurface& s = cache.surface(co.face);
    BRepAdaptor_Curve& curve = cache.curve(co.edge);
    auto eval = [&](double u, double v) { return s.d1(u, v); };
    auto at = [&](double x, double uv[2], double d1[2]) {
        const gp_Pnt2d seed = pc.Value(x);
        gp_Pnt q;
        gp_Vec dq;
        curve.D1(x, q, dq);
        // The kernel's own projection: a seeded descent, and its global
        // search where the file's pcurve is too far off for the descent.
        const double p[3] = {q.X(), q.Y(), q.Z()}, from[2] = {seed.X(), seed.Y()};
        capmesh_face_projection r{};
        if (!CAPMESH_SUCCEEDED(occ_project_face(model, co.face, p, from, &r))) r.uv[0] = from[0], r.uv[1] = from[1];
        uv[0] = r.uv[0];
        uv[1] = r.uv[1];
        if (!d1) return;
        const ks::SurfacePoint2 d = eval(r.uv[0], r.uv[1]);
        const ks::P3 c1{dq.X(), dq.Y(), dq.Z()};
        const double a11 = ks::dot3(d.du, d.du), a12 = ks::dot3(d.du, d.dv), a22 = ks::dot3(d.dv, d.dv);
        const double b1 = ks::dot3(d.du, c1), b2 = ks::dot3(d.dv, c1), det = a11 * a22 - a12 * a12;
        d1[0] = det != 0 ? (a22 * b1 - a12 * b2) / det : 0;
        d1[1] = det != 0 ? (a11 * b2 - a12 * b1) / det : 0;
    };
    const EdgeRec& e = model->m.edges[static_cast<size_t>(co.edge)];
    double d1[2] = {0, 0};
    at(t, out->uv, order >= 1 ? d1 : nullptr);
    if (order >= 1) {
        out->d1[0] = d1[0];
        out->d1[1] = d1[1];
    }
    if (order >= 2) {
        const double h = 1e-5 * (e.t1 - e.t0), lo = std::max(e.t0, t - h), hi = std::min(e.t1, t + h);
        double ua[2], ub[2], da[2], db[2];
        at(lo, ua, da);
        at(hi, ub, db);
        for (int i = 0; i < 2; ++i) out->d2[i] = hi > lo ? (db[i] - da[i]) / (hi - lo) : 0;
    }
    return status;
}

capmesh_status occ_eval_pcurve(const capmesh_model* model, int32_t coedge, double t, int32_t order,
                               capmesh_pcurve_eval* out) {
    CHECK_INDEX(model, CAPMESH_COEDGE, coedge, "coedge");
    return guarded([&]() -> capmesh_status {
        Geom2dAdaptor_Curve& c = model->m.cache().pcurve(coedge);
        if (c.Curve().IsNull()) return fail(CAPMESH_FAILURE, "coedge " + std::to_string(coedge) + " has no pcurve");
        const EdgeRec& e = model->m.edges[static_cast<size_t>(model->m.coedges[static_cast<size_t>(coedge)].edge)];
        const capmesh_status status = (t < e.t0 || t > e.t1) ? CAPMESH_DEGRADED : CAPMESH_OK;
        t = std::clamp(t, e.t0, e.t1);
        const CoedgeRec& co = model->m.coedges[static_cast<size_t>(coedge)];
        if (co.reproject) return reprojected_pcurve(model, co, c, t, order, out, status);
        gp_Pnt2d p;
        gp_Vec2d d1, d2;
        if (order >= 2) c.D2(t, p, d1, d2);
        else if (order == 1) c.D1(t, p, d1);
        else c.D0(t, p);
        out->uv[0] = p.X();
        out->uv[1] = p.Y();
        if (order >= 1) {
            out->d1[0] = d1.X();
            out->d1[1] = d1.Y();
        }
        if (order >= 2) {
            out->d2[0] = d2.X();
            out->d2[1] = d2.Y();
        }
        return status;
    });
}

capmesh_status occ_face_normal(const capmesh_model* model, int32_t face, const double uv[2], double n[3]) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    return guarded([&]() -> capmesh_status {
        const FaceRec& f = model->m.faces[static_cast<size_t>(face)];
        FaceSurface& s = model->m.cache().surface(face);
        auto tangents = [&](double u, double v, ks::P3& du, ks::P3& dv) {
            const ks::SurfacePoint2 d = s.d1(u, v);
            du = d.du;
            dv = d.dv;
        };
        ks::P3 du, dv, c;
        tangents(uv[0], uv[1], du, dv);
        if (ks::regular_normal(du, dv, c)) {
            const ks::P3 unit = ks::unit3(c);
            for (int i = 0; i < 3; ++i) n[i] = unit[static_cast<size_t>(i)] * f.sense;
            return CAPMESH_OK;
        }
        // Singular point: the limit of the normals around it.
        const double box[4] = {f.u0, f.u1, f.v0, f.v1};
        if (ks::ring_normal(tangents, uv[0], uv[1], box, c)) {
            for (int i = 0; i < 3; ++i) n[i] = c[static_cast<size_t>(i)] * f.sense;
            return CAPMESH_DEGRADED;
        }
        return fail(CAPMESH_FAILURE, "face_normal: no tangent plane near this point");
    });
}

capmesh_status occ_project_face(const capmesh_model* model, int32_t face, const double p[3], const double* seed,
                                capmesh_face_projection* out) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        return fail(CAPMESH_BAD_INPUT, "project_face: the point is not finite");
    return guarded([&]() -> capmesh_status {
        const FaceRec& f = model->m.faces[static_cast<size_t>(face)];
        ThreadCache& cache = model->m.cache();
        FaceSurface& s = cache.surface(face);
        const ks::UvBox box{f.u0, f.u1, f.v0, f.v1};
        const ks::P3 q{p[0], p[1], p[2]};
        const double* b = model->m.bbox;
        const double scale = std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2], 1e-300});
        auto eval = [&](double u, double v) { return s.d2(u, v); };
        const double on_surface = 0.5 * (1e-12 * scale) * (1e-12 * scale), near = 0.5 * (1e-3 * scale) * (1e-3 * scale);

        ks::DescentResult best{0, 0, 1e300, {}};
        if (seed) {
            double u = seed[0], v = seed[1];
            to_domain(f, u, v);
            best = ks::descend(eval, q, u, v, box, scale);
        }
        bool accept = seed && (best.f <= on_surface || (best.f <= near && ks::interior_critical(best.at, q, best.u, best.v, box)));
        if (!accept) {
            // The nearest point of a cached grid over the face, descended:
            // most global searches end here. ShapeAnalysis, below, builds its
            // search grid again on every call, which was most of a run's time
            // on B-spline faces. Accepted: a foot point inside the box, or
            // the same point of its sides as the seeded descent found.
            const auto& grid = cache.samples(face);
            // The three nearest grid points: from the nearest alone the
            // descent can end in a local minimum where the surface folds
            // back (a dense B-spline's corner), its foot point a good way off.
            std::array<size_t, 3> nearest{0, 0, 0};
            std::array<double, 3> nearest_d2{1e300, 1e300, 1e300};
            for (size_t i = 0; i < grid.size(); ++i) {
                const auto& g = grid[i];
                double d2 = (g[0] - p[0]) * (g[0] - p[0]) + (g[1] - p[1]) * (g[1] - p[1]) + (g[2] - p[2]) * (g[2] - p[2]);
                size_t at = i;
                for (size_t k = 0; k < 3; ++k)
                    if (d2 < nearest_d2[k]) std::swap(d2, nearest_d2[k]), std::swap(at, nearest[k]);
            }
            ks::DescentResult g = ks::descend(eval, q, grid[nearest[0]][3], grid[nearest[0]][4], box, scale);
            for (size_t k = 1; k < 3 && g.f > on_surface && nearest_d2[k] < 1e300; ++k) {
                const ks::DescentResult other = ks::descend(eval, q, grid[nearest[k]][3], grid[nearest[k]][4], box, scale);
                if (other.f < g.f) g = other;
            }
            // On a seam, the same point on the other side too: the descent
            // does not cross the box's sides.
            double twin[2] = {grid[nearest[0]][3], grid[nearest[0]][4]};
            if (f.periodic_u && (twin[0] <= f.u0 || twin[0] >= f.u1)) twin[0] = twin[0] <= f.u0 ? f.u1 : f.u0;
            if (f.periodic_v && (twin[1] <= f.v0 || twin[1] >= f.v1)) twin[1] = twin[1] <= f.v0 ? f.v1 : f.v0;
            if (twin[0] != grid[nearest[0]][3] || twin[1] != grid[nearest[0]][4]) {
                const ks::DescentResult t = ks::descend(eval, q, twin[0], twin[1], box, scale);
                if (t.f < g.f) g = t;
            }
            const double same = 1e-9 * std::max(f.u1 - f.u0, f.v1 - f.v0);
            const bool agrees = seed && std::abs(g.u - best.u) <= same && std::abs(g.v - best.v) <= same;
            if (g.f < best.f * (1 - 1e-9) || !seed) best = g;
            // A critical point only where the distance is a minimum: from a
            // cone's apex row the descent can stop on the opposite generator,
            // a maximum across it.
            accept = best.f <= on_surface || (agrees && ks::kkt_point(eval, q, best.u, best.v, box)) ||
                     (ks::interior_critical(eval, q, best.u, best.v, box) && ks::local_minimum(eval, q, best.u, best.v));
        }
        if (!accept) {
            // ShapeAnalysis finds the global answer robustly at poles and
            // seams; the descent then polishes it inside the face's box.
            const gp_Pnt2d guess = cache.analysis(face).ValueOfUV(gp_Pnt(p[0], p[1], p[2]), 1e-9 * scale);
            double u = guess.X(), v = guess.Y();
            to_domain(f, u, v);
            const ks::DescentResult r = ks::descend(eval, q, u, v, box, scale);
            if (r.f < best.f * (1 - 1e-9)) best = r;  // unseeded, best is the grid's descent
            // And a coarse grid, for faces whose box ShapeAnalysis does not know.
            if (best.f > on_surface) {
                for (int i = 0; i <= 6; ++i)
                    for (int j = 0; j <= 6; ++j) {
                        const double gu = f.u0 + (f.u1 - f.u0) * (0.001 + 0.998 * i / 6.0);
                        const double gv = f.v0 + (f.v1 - f.v0) * (0.001 + 0.998 * j / 6.0);
                        const double gf = ks::half_sq3(s.point(gu, gv), q);
                        if (gf < best.f * 0.25) {
                            const ks::DescentResult g = ks::descend(eval, q, gu, gv, box, scale);
                            if (g.f < best.f) best = g;
                        }
                    }
            }
        }
        if (seed && f.periodic_u) best.u = ks::seed_side(best.u, seed[0], f.period_u, f.u0, f.u1);
        if (seed && f.periodic_v) best.v = ks::seed_side(best.v, seed[1], f.period_v, f.v0, f.v1);
        const ks::P3 r = s.point(best.u, best.v);
        out->uv[0] = best.u;
        out->uv[1] = best.v;
        put(r, out->p);
        out->distance = std::sqrt(2 * ks::half_sq3(r, q));
        return CAPMESH_OK;
    });
}

capmesh_status occ_project_face_near(const capmesh_model* model, int32_t face, const double p[3], const double seed[2],
                                     capmesh_face_projection* out) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || !seed || !std::isfinite(seed[0]) ||
        !std::isfinite(seed[1]))
        return fail(CAPMESH_BAD_INPUT, "project_face_near: the point or the seed is not finite");
    return guarded([&]() -> capmesh_status {
        const FaceRec& f = model->m.faces[static_cast<size_t>(face)];
        FaceSurface& s = model->m.cache().surface(face);
        const ks::UvBox box{f.u0, f.u1, f.v0, f.v1};
        const ks::P3 q{p[0], p[1], p[2]};
        const double* b = model->m.bbox;
        const double scale = std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2], 1e-300});
        auto eval = [&](double u, double v) { return s.d2(u, v); };
        double u = seed[0], v = seed[1];
        to_domain(f, u, v);
        const ks::DescentResult r = ks::descend(eval, q, u, v, box, scale);
        // A descent stopped on a side of the box (seam, pole, border) is not
        // a foot point: the global search decides.
        if (!ks::interior_critical(r.at, q, r.u, r.v, box)) return occ_project_face(model, face, p, seed, out);
        const ks::P3& x = r.at.p;
        out->uv[0] = r.u;
        out->uv[1] = r.v;
        put(x, out->p);
        out->distance = std::sqrt(2 * ks::half_sq3(x, q));
        return CAPMESH_OK;
    });
}

const capmesh_kernel_local_projection k_local_projection = {sizeof(capmesh_kernel_local_projection),
                                                            occ_project_face_near};

capmesh_status occ_project_edge(const capmesh_model* model, int32_t edge, const double p[3], const double* seed,
                                double* t, double closest[3], double* dist) {
    CHECK_INDEX(model, CAPMESH_EDGE, edge, "edge");
    return guarded([&]() -> capmesh_status {
        const EdgeRec& e = model->m.edges[static_cast<size_t>(edge)];
        const gp_Pnt q(p[0], p[1], p[2]);
        if (e.degenerate || e.type == CAPMESH_GEOM_NONE) {
            *t = seed ? std::clamp(*seed, e.t0, e.t1) : e.t0;
            occ_eval_vertex(model, e.v0, closest);
            *dist = q.Distance(gp_Pnt(closest[0], closest[1], closest[2]));
            return CAPMESH_OK;
        }
        BRepAdaptor_Curve& c = model->m.cache().curve(edge);
        gp_Pnt proj;
        double param = 0;
        const ShapeAnalysis_Curve sac;
        *dist = seed ? sac.NextProject(*seed, c, q, 1e-9, proj, param) : sac.Project(c, q, 1e-9, proj, param);
        // Newton from a seed can stop where the distance is greatest (the far
        // side of a closed curve from a seed beside its seam): a result
        // farther than the seed's own point is no projection, and the global
        // search answers instead.
        if (seed && *dist > q.Distance(c.Value(std::clamp(*seed, e.t0, e.t1))) * (1 + 1e-12) + 1e-300)
            *dist = sac.Project(c, q, 1e-9, proj, param);
        *t = std::clamp(param, e.t0, e.t1);
        put(proj, closest);
        return CAPMESH_OK;
    });
}

capmesh_status occ_face_curvature(const capmesh_model* model, int32_t face, const double uv[2], capmesh_curvature* out) {
    CHECK_INDEX(model, CAPMESH_FACE, face, "face");
    return guarded([&]() -> capmesh_status {
        const FaceRec& f = model->m.faces[static_cast<size_t>(face)];
        const ks::SurfacePoint2 d = model->m.cache().surface(face).d2(uv[0], uv[1]);
        const ks::PrincipalCurvatures pc = ks::principal_curvatures(d);
        ks::write_curvature(pc, f.sense, out);
        return pc.valid ? CAPMESH_OK : CAPMESH_DEGRADED;
    });
}

capmesh_status occ_edge_curvature(const capmesh_model* model, int32_t edge, double t, double* k) {
    capmesh_curve_eval e{};
    const capmesh_status s = occ_eval_edge(model, edge, t, 2, &e);
    if (!CAPMESH_SUCCEEDED(s)) return s;
    const gp_Vec d1(e.d1[0], e.d1[1], e.d1[2]), d2(e.d2[0], e.d2[1], e.d2[2]);
    const double m = d1.Magnitude();
    *k = m > 0 ? d1.Crossed(d2).Magnitude() / (m * m * m) : 0;
    return CAPMESH_OK;
}

capmesh_status occ_bounding_box(const capmesh_model* model, capmesh_entity e, double box[6]) {
    if (!valid(model->m, e.kind, e.index)) return fail(CAPMESH_BAD_INPUT, "bounding_box: no such entity");
    return guarded([&]() -> capmesh_status {
        const OccModel& m = model->m;
        TopoDS_Shape s;
        switch (e.kind) {
            case CAPMESH_VERTEX: s = m.vertex_map(e.index + 1); break;
            case CAPMESH_EDGE: s = m.edges[static_cast<size_t>(e.index)].edge; break;
            case CAPMESH_COEDGE: s = m.coedges[static_cast<size_t>(e.index)].oriented; break;
            case CAPMESH_FACE: s = m.faces[static_cast<size_t>(e.index)].face; break;
            case CAPMESH_LOOP: s = m.faces[static_cast<size_t>(m.loops[static_cast<size_t>(e.index)].face)].face; break;
            case CAPMESH_SHELL: s = m.shell_map(e.index + 1); break;
            case CAPMESH_REGION: s = m.solid_map(e.index + 1); break;
            default: std::memcpy(box, m.bbox, 6 * sizeof(double)); return CAPMESH_OK;
        }
        // From the geometry, tight: a triangulation stored in the file (old
        // BREP files carry one) can lie inside the surface by its sag, or
        // belong to an earlier shape.
        Bnd_Box b;
        BRepBndLib::AddOptimal(s, b, false, false);
        if (b.IsVoid()) return fail(CAPMESH_FAILURE, "bounding_box: the entity has no geometry");
        b.Get(box[0], box[1], box[2], box[3], box[4], box[5]);
        return CAPMESH_OK;
    });
}

capmesh_status occ_tolerance(const capmesh_model* model, capmesh_entity e, double* out) {
    if (!valid(model->m, e.kind, e.index)) return fail(CAPMESH_BAD_INPUT, "tolerance: no such entity");
    const OccModel& m = model->m;
    switch (e.kind) {
        case CAPMESH_VERTEX: *out = BRep_Tool::Tolerance(TopoDS::Vertex(m.vertex_map(e.index + 1))); break;
        case CAPMESH_EDGE: *out = m.edges[static_cast<size_t>(e.index)].tolerance; break;
        case CAPMESH_COEDGE:
            *out = m.edges[static_cast<size_t>(m.coedges[static_cast<size_t>(e.index)].edge)].tolerance;
            break;
        case CAPMESH_FACE: *out = m.faces[static_cast<size_t>(e.index)].tolerance; break;
        default: *out = m.tolerance;
    }
    return CAPMESH_OK;
}

const void* occ_get_extension(const char* id) {
    if (id && std::strcmp(id, CAPMESH_EXT_LOCAL_PROJECTION) == 0) return &k_local_projection;
    return nullptr;
}

const char* const k_extensions[] = {"step", "stp", "iges", "igs", "brep", "brp", nullptr};

capmesh_kernel make_kernel() {
    capmesh_kernel k{};
    k.struct_size = sizeof(capmesh_kernel);
    // Every query reads the immutable B-rep and evaluates through adaptors
    // owned by the calling thread (OccModel::cache), so queries may run
    // concurrently on one model.
    k.thread_safety = CAPMESH_THREAD_CONCURRENT_QUERIES;
    k.file_extensions = k_extensions;
    k.load_file = occ_load_file;
    k.release_model = occ_release;
    k.last_error = occ_last_error;
    k.count = occ_count;
    k.adjacent = occ_adjacent;
    k.model_info = occ_model_info;
    k.face_info = occ_face_info;
    k.edge_info = occ_edge_info;
    k.coedge_info = occ_coedge_info;
    k.eval_vertex = occ_eval_vertex;
    k.eval_edge = occ_eval_edge;
    k.eval_face = occ_eval_face;
    k.eval_pcurve = occ_eval_pcurve;
    k.face_normal = occ_face_normal;
    k.project_face = occ_project_face;
    k.project_edge = occ_project_edge;
    k.face_curvature = occ_face_curvature;
    k.edge_curvature = occ_edge_curvature;
    k.bounding_box = occ_bounding_box;
    k.tolerance = occ_tolerance;
    k.get_extension = occ_get_extension;
    return k;
}

const capmesh_kernel k_kernel = make_kernel();

capmesh_status occ_init(const capmesh_host*, char* error, size_t capacity) {
    try {
        // OCC's readers print to stdout; the host owns the terminal.
        Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
        return CAPMESH_OK;
    } catch (const Standard_Failure& e) {
        std::snprintf(error, capacity, "OpenCASCADE initialisation failed: %s", e.GetMessageString());
        return CAPMESH_FAILURE;
    }
}
void occ_deinit() {}
const void* occ_get_interface(const char* id) {
    return id && std::strcmp(id, CAPMESH_KERNEL_INTERFACE) == 0 ? &k_kernel : nullptr;
}

const capmesh_plugin_descriptor k_descriptor = {
    sizeof(capmesh_plugin_descriptor),
    "org.capmesh.occ",
    "occ",
    "0.1.0",
    "OpenCASCADE 7.6 kernel: STEP, IGES and BREP",
    CAPMESH_PLUGIN_KERNEL,
    CAPMESH_CAP_KERNEL_LOAD_FILE | CAPMESH_CAP_KERNEL_SECOND_DERIV | CAPMESH_CAP_KERNEL_SEEDED_PROJECT |
        CAPMESH_CAP_KERNEL_CURVATURE | CAPMESH_CAP_KERNEL_REGIONS,
};

const capmesh_plugin k_plugin = {
    sizeof(capmesh_plugin), {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR}, &k_descriptor, occ_init, occ_deinit,
    occ_get_interface,
};

}  // namespace

extern "C" CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    return host_abi && host_abi->major == CAPMESH_ABI_MAJOR ? &k_plugin : nullptr;
}
