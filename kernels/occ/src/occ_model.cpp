#include "occ_model.h"

#include <BRepBndLib.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Geom2d_Curve.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <atomic>
#include <unordered_map>

namespace capmesh::occ {

namespace {

capmesh_geometry_type surface_type(GeomAbs_SurfaceType t) {
    switch (t) {
        case GeomAbs_Plane: return CAPMESH_GEOM_PLANE;
        case GeomAbs_Cylinder: return CAPMESH_GEOM_CYLINDER;
        case GeomAbs_Cone: return CAPMESH_GEOM_CONE;
        case GeomAbs_Sphere: return CAPMESH_GEOM_SPHERE;
        case GeomAbs_Torus: return CAPMESH_GEOM_TORUS;
        case GeomAbs_BezierSurface:
        case GeomAbs_BSplineSurface: return CAPMESH_GEOM_BSPLINE;
        case GeomAbs_SurfaceOfRevolution: return CAPMESH_GEOM_REVOLUTION;
        case GeomAbs_SurfaceOfExtrusion: return CAPMESH_GEOM_EXTRUSION;
        case GeomAbs_OffsetSurface: return CAPMESH_GEOM_OFFSET;
        default: return CAPMESH_GEOM_OTHER;
    }
}

capmesh_geometry_type curve_type(GeomAbs_CurveType t) {
    switch (t) {
        case GeomAbs_Line: return CAPMESH_GEOM_LINE;
        case GeomAbs_Circle: return CAPMESH_GEOM_CIRCLE;
        case GeomAbs_Ellipse: return CAPMESH_GEOM_ELLIPSE;
        case GeomAbs_BezierCurve:
        case GeomAbs_BSplineCurve: return CAPMESH_GEOM_BSPLINE;
        default: return CAPMESH_GEOM_OTHER;
    }
}

int index_of(const TopTools_IndexedMapOfShape& map, const TopoDS_Shape& s) { return map.FindIndex(s) - 1; }

std::atomic<uint64_t> g_next_serial{1};

}  // namespace

OccModel::OccModel(const TopoDS_Shape& shape, std::string unit, double unit_m, bool native)
    : file_unit(std::move(unit)), length_unit_m(unit_m), native_bsplines(native), serial_(g_next_serial++) {
    TopExp::MapShapes(shape, TopAbs_VERTEX, vertex_map);
    TopExp::MapShapes(shape, TopAbs_EDGE, edge_map);
    TopExp::MapShapes(shape, TopAbs_FACE, face_map);
    TopExp::MapShapes(shape, TopAbs_SHELL, shell_map);
    TopExp::MapShapes(shape, TopAbs_SOLID, solid_map);

    vertex_edges.resize(static_cast<size_t>(vertex_map.Extent()));
    for (int i = 1; i <= vertex_map.Extent(); ++i)
        tolerance = std::max(tolerance, BRep_Tool::Tolerance(TopoDS::Vertex(vertex_map(i))));

    edges.resize(static_cast<size_t>(edge_map.Extent()));
    for (int i = 1; i <= edge_map.Extent(); ++i) {
        EdgeRec& e = edges[static_cast<size_t>(i - 1)];
        e.edge = TopoDS::Edge(edge_map(i).Oriented(TopAbs_FORWARD));
        TopoDS_Vertex a, b;
        TopExp::Vertices(e.edge, a, b);
        e.v0 = a.IsNull() ? -1 : index_of(vertex_map, a);
        e.v1 = b.IsNull() ? e.v0 : index_of(vertex_map, b);
        if (e.v0 < 0) e.v0 = e.v1;
        e.degenerate = BRep_Tool::Degenerated(e.edge);
        BRep_Tool::Range(e.edge, e.t0, e.t1);
        e.tolerance = BRep_Tool::Tolerance(e.edge);
        // The contract: a degenerate edge's tolerance is its vertex's (the
        // edge's own says nothing of where the collapsed side lies).
        if (e.degenerate && !a.IsNull()) e.tolerance = std::max(e.tolerance, BRep_Tool::Tolerance(a));
        if (!e.degenerate && BRep_Tool::IsGeometric(e.edge)) e.type = curve_type(BRepAdaptor_Curve(e.edge).GetType());
        else e.type = CAPMESH_GEOM_NONE;
        if (e.v0 >= 0) vertex_edges[static_cast<size_t>(e.v0)].push_back(i - 1);
        if (e.v1 >= 0 && e.v1 != e.v0) vertex_edges[static_cast<size_t>(e.v1)].push_back(i - 1);
    }

    faces.resize(static_cast<size_t>(face_map.Extent()));
    for (int fi = 1; fi <= face_map.Extent(); ++fi) {
        FaceRec& f = faces[static_cast<size_t>(fi - 1)];
        f.face = TopoDS::Face(face_map(fi));
        // An INTERNAL or EXTERNAL face (a root shape stored so, a face inside
        // a solid) has no outward side, and the wire explorer walks none of
        // its edges: it is taken as FORWARD.
        if (f.face.Orientation() == TopAbs_INTERNAL || f.face.Orientation() == TopAbs_EXTERNAL)
            f.face = TopoDS::Face(f.face.Oriented(TopAbs_FORWARD));
        f.sense = f.face.Orientation() == TopAbs_REVERSED ? -1 : 1;
        BRepTools::UVBounds(f.face, f.u0, f.u1, f.v0, f.v1);
        const BRepAdaptor_Surface s(f.face, Standard_False);
        f.type = surface_type(s.GetType());
        f.periodic_u = s.IsUPeriodic();
        f.periodic_v = s.IsVPeriodic();
        f.period_u = f.periodic_u ? s.UPeriod() : 0;
        f.period_v = f.periodic_v ? s.VPeriod() : 0;
        f.tolerance = BRep_Tool::Tolerance(f.face);
        tolerance = std::max(tolerance, f.tolerance);

        // Loops: the outer wire first, each walked in order. Orientation is
        // made to follow the contract (outer loop counter-clockwise in uv) by
        // the signed area of the outer loop's pcurves.
        const TopoDS_Wire outer = BRepTools::OuterWire(f.face);
        std::vector<TopoDS_Wire> wires;
        if (!outer.IsNull()) wires.push_back(outer);
        for (TopExp_Explorer w(f.face, TopAbs_WIRE); w.More(); w.Next())
            if (!w.Current().IsSame(outer)) wires.push_back(TopoDS::Wire(w.Current()));
        std::vector<std::vector<CoedgeRec>> face_loops;
        for (const TopoDS_Wire& wire : wires) {
            std::vector<CoedgeRec> loop;
            for (BRepTools_WireExplorer x(wire, f.face); x.More(); x.Next()) {
                CoedgeRec c;
                c.oriented = x.Current();
                c.edge = index_of(edge_map, c.oriented);
                c.sense = c.oriented.Orientation() == TopAbs_REVERSED ? -1 : 1;
                c.face = fi - 1;
                loop.push_back(c);
            }
            // A wire the explorer cannot order (e.g. broken): take it as stored.
            if (loop.empty())
                for (TopExp_Explorer x(wire, TopAbs_EDGE); x.More(); x.Next()) {
                    CoedgeRec c;
                    c.oriented = TopoDS::Edge(x.Current());
                    c.edge = index_of(edge_map, c.oriented);
                    c.sense = c.oriented.Orientation() == TopAbs_REVERSED ? -1 : 1;
                    c.face = fi - 1;
                    loop.push_back(c);
                }
            if (!loop.empty()) face_loops.push_back(std::move(loop));
        }
        // Signed area of the outer loop in uv (shoelace over pcurve samples).
        auto signed_area = [&](const std::vector<CoedgeRec>& loop) {
            double area = 0;
            for (const CoedgeRec& c : loop) {
                double a = 0, b = 0;
                const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(c.oriented, f.face, a, b);
                if (pc.IsNull()) continue;
                const int n = 16;
                for (int k = 0; k < n; ++k) {
                    double t0 = a + (b - a) * k / n, t1 = a + (b - a) * (k + 1) / n;
                    if (c.sense < 0) {
                        t0 = b - (b - a) * k / n;
                        t1 = b - (b - a) * (k + 1) / n;
                    }
                    const gp_Pnt2d p = pc->Value(t0), q = pc->Value(t1);
                    area += p.X() * q.Y() - q.X() * p.Y();
                }
            }
            return 0.5 * area;
        };
        if (!face_loops.empty() && signed_area(face_loops.front()) < 0) {
            for (auto& loop : face_loops) {
                std::reverse(loop.begin(), loop.end());
                for (auto& c : loop) c.sense = -c.sense;
            }
        }
        for (auto& loop : face_loops) {
            LoopRec rec;
            rec.face = fi - 1;
            const int li = static_cast<int>(loops.size());
            for (auto& c : loop) {
                c.loop = li;
                rec.coedges.push_back(static_cast<int>(coedges.size()));
                edges[static_cast<size_t>(c.edge)].coedges.push_back(static_cast<int>(coedges.size()));
                coedges.push_back(c);
            }
            f.loops.push_back(li);
            loops.push_back(std::move(rec));
        }
    }
    // Seams: an edge used twice by one face.
    for (const EdgeRec& e : edges)
        for (size_t a = 0; a < e.coedges.size(); ++a)
            for (size_t b = a + 1; b < e.coedges.size(); ++b) {
                CoedgeRec &ca = coedges[static_cast<size_t>(e.coedges[a])], &cb = coedges[static_cast<size_t>(e.coedges[b])];
                if (ca.face == cb.face && !e.degenerate) {
                    ca.seam_partner = e.coedges[b];
                    cb.seam_partner = e.coedges[a];
                }
            }

    // Pcurves that do not follow their edge at equal parameter, as the
    // kernel contract wants: 33 samples each.
    for (CoedgeRec& c : coedges) {
        const EdgeRec& e = edges[static_cast<size_t>(c.edge)];
        const FaceRec& f = faces[static_cast<size_t>(c.face)];
        if (e.degenerate || !BRep_Tool::IsGeometric(e.edge)) continue;
        double a = 0, b = 0;
        const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(c.oriented, f.face, a, b);
        if (pc.IsNull()) continue;
        const BRepAdaptor_Curve curve(e.edge);
        const BRepAdaptor_Surface surface(f.face, Standard_False);
        const double limit = 2 * std::max(e.tolerance, f.tolerance);
        for (int k = 0; k <= 32 && !c.reproject; ++k) {
            const double t = e.t0 + (e.t1 - e.t0) * k / 32;
            const gp_Pnt2d uv = pc->Value(t);
            c.reproject = surface.Value(uv.X(), uv.Y()).Distance(curve.Value(t)) > limit;
        }
    }

    shell_faces.resize(static_cast<size_t>(shell_map.Extent()));
    shell_region.assign(static_cast<size_t>(shell_map.Extent()), -1);
    for (int s = 1; s <= shell_map.Extent(); ++s)
        for (TopExp_Explorer x(shell_map(s), TopAbs_FACE); x.More(); x.Next()) {
            const int f = index_of(face_map, x.Current());
            auto& list = shell_faces[static_cast<size_t>(s - 1)];
            if (std::find(list.begin(), list.end(), f) == list.end()) list.push_back(f);
            if (faces[static_cast<size_t>(f)].shell < 0) faces[static_cast<size_t>(f)].shell = s - 1;
        }
    region_shells.resize(static_cast<size_t>(solid_map.Extent()));
    for (int r = 1; r <= solid_map.Extent(); ++r)
        for (TopExp_Explorer x(solid_map(r), TopAbs_SHELL); x.More(); x.Next()) {
            const int s = index_of(shell_map, x.Current());
            auto& list = region_shells[static_cast<size_t>(r - 1)];
            if (std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
            shell_region[static_cast<size_t>(s)] = r - 1;
        }

    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    if (!box.IsVoid()) box.Get(bbox[0], bbox[1], bbox[2], bbox[3], bbox[4], bbox[5]);
}

ThreadCache& OccModel::cache() const {
    // Fast path: this thread has seen this model. Serials are never reused,
    // so an entry left by a released model can never be hit again.
    thread_local std::unordered_map<uint64_t, ThreadCache*> mine;
    if (auto it = mine.find(serial_); it != mine.end()) return *it->second;
    std::lock_guard<std::mutex> lock(mutex_);
    caches_.push_back(std::make_unique<ThreadCache>(*this));
    mine[serial_] = caches_.back().get();
    return *caches_.back();
}

ThreadCache::ThreadCache(const OccModel& m)
    : model_(m),
      surfaces_(m.faces.size()),
      curves_(m.edges.size()),
      pcurves_(m.coedges.size()),
      analyses_(m.faces.size()),
      samples_(m.faces.size()) {}

FaceSurface& ThreadCache::surface(int face) {
    auto& slot = surfaces_[static_cast<size_t>(face)];
    if (!slot) {
        const FaceRec& f = model_.faces[static_cast<size_t>(face)];
        const double box[4] = {f.u0, f.u1, f.v0, f.v1};
        slot = std::make_unique<FaceSurface>(f.face, box, model_.native_bsplines);
    }
    return *slot;
}

BRepAdaptor_Curve& ThreadCache::curve(int edge) {
    auto& slot = curves_[static_cast<size_t>(edge)];
    if (!slot) slot = std::make_unique<BRepAdaptor_Curve>(model_.edges[static_cast<size_t>(edge)].edge);
    return *slot;
}

Geom2dAdaptor_Curve& ThreadCache::pcurve(int coedge) {
    auto& slot = pcurves_[static_cast<size_t>(coedge)];
    if (!slot) {
        const CoedgeRec& c = model_.coedges[static_cast<size_t>(coedge)];
        double a = 0, b = 0;
        const Handle(Geom2d_Curve) pc =
            BRep_Tool::CurveOnSurface(c.oriented, model_.faces[static_cast<size_t>(c.face)].face, a, b);
        slot = pc.IsNull() ? std::make_unique<Geom2dAdaptor_Curve>() : std::make_unique<Geom2dAdaptor_Curve>(pc, a, b);
    }
    return *slot;
}

ShapeAnalysis_Surface& ThreadCache::analysis(int face) {
    auto& slot = analyses_[static_cast<size_t>(face)];
    if (!slot) slot = std::make_unique<ShapeAnalysis_Surface>(BRep_Tool::Surface(model_.faces[static_cast<size_t>(face)].face));
    return *slot;
}

const std::vector<std::array<double, 5>>& ThreadCache::samples(int face) {
    auto& grid = samples_[static_cast<size_t>(face)];
    if (!grid.empty()) return grid;
    // 17 x 17 points: fine enough that the nearest one descends to the
    // closest point on the faces of the corpus, coarse enough to scan.
    constexpr int kSteps = 16;
    const FaceRec& f = model_.faces[static_cast<size_t>(face)];
    FaceSurface& s = surface(face);
    grid.reserve((kSteps + 1) * (kSteps + 1));
    for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; j <= kSteps; ++j) {
            const double u = f.u0 + (f.u1 - f.u0) * i / kSteps, v = f.v0 + (f.v1 - f.v0) * j / kSteps;
            const kernel_support::P3 p = s.point(u, v);
            grid.push_back({p[0], p[1], p[2], u, v});
        }
    return grid;
}

}  // namespace capmesh::occ
