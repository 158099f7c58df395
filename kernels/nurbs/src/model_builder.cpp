#include "model_builder.h"

#include <stdexcept>

namespace capmesh::nurbs {

KnotVector clamped_uniform(int degree, int poles, double t0, double t1) {
    std::vector<double> k;
    for (int i = 0; i <= degree; ++i) k.push_back(t0);
    const int inner = poles - degree - 1;
    for (int i = 1; i <= inner; ++i) k.push_back(t0 + (t1 - t0) * i / (inner + 1));
    for (int i = 0; i <= degree; ++i) k.push_back(t1);
    return KnotVector(degree, k, poles, false);
}

Curve2 line_pcurve(const Vec2& a, const Vec2& b, double t0, double t1) {
    return Curve2(KnotVector(1, {t0, t0, t1, t1}, 2, false), {a, b});
}

Curve3 side_curve(const NurbsSurface& s, Side side) {
    std::vector<Vec3> poles;
    std::vector<double> weights;
    const bool along_u = side == kVMin || side == kVMax;
    const int count = along_u ? s.nu() : s.nv();
    for (int k = 0; k < count; ++k) {
        const int i = along_u ? k : (side == kUMin ? 0 : s.nu() - 1);
        const int j = along_u ? (side == kVMin ? 0 : s.nv() - 1) : k;
        poles.push_back(s.pole(i, j));
        weights.push_back(s.weight(i, j));
    }
    const KnotVector& k = along_u ? s.u_knots() : s.v_knots();
    if (s.weights().empty()) weights.clear();
    return Curve3(KnotVector(k.degree(), k.knots(), count, false), std::move(poles), std::move(weights));
}

int ModelBuilder::vertex(const Vec3& p) {
    for (size_t i = 0; i < m_.vertices.size(); ++i)
        if (distance(m_.vertices[i].p, p) <= m_.tolerance) return static_cast<int>(i);
    m_.vertices.push_back({p, ""});
    return static_cast<int>(m_.vertices.size() - 1);
}

int ModelBuilder::edge(const Curve3& c, const std::string& name) { return edge(c, c.start(), c.end(), name); }

int ModelBuilder::degenerate_edge(const Vec3& p, double t0, double t1, const std::string& name) {
    Edge d;
    d.degenerate = true;
    d.t0 = t0;
    d.t1 = t1;
    d.v0 = d.v1 = vertex(p);
    d.name = name;
    m_.edges.push_back(d);
    return static_cast<int>(m_.edges.size() - 1);
}

int ModelBuilder::edge(const Curve3& c, double t0, double t1, const std::string& name) {
    auto same = [&](const Edge& e) {
        if (!e.curve) return false;
        for (int s = 0; s <= 6; ++s) {
            const double a = t0 + (t1 - t0) * s / 6.0, b = e.t0 + (e.t1 - e.t0) * s / 6.0;
            if (distance(c.point(a), e.curve->point(b)) > m_.tolerance) return false;
        }
        return true;
    };
    for (size_t i = 0; i < m_.edges.size(); ++i)
        if (same(m_.edges[i])) return static_cast<int>(i);
    Edge e;
    e.curve = c;
    e.t0 = t0;
    e.t1 = t1;
    e.v0 = vertex(c.point(t0));
    e.v1 = vertex(c.point(t1));
    e.name = name;
    m_.edges.push_back(std::move(e));
    return static_cast<int>(m_.edges.size() - 1);
}

int ModelBuilder::patch_face(const NurbsSurface& s, int sense, const std::string& name,
                             const std::string side_names[4]) {
    return face(s, sense, {patch_loop(s, side_names)}, name);
}

std::vector<ModelBuilder::Use> ModelBuilder::patch_loop(const NurbsSurface& s, const std::string side_names[4]) {
    const double u0 = s.u_knots().start(), u1 = s.u_knots().end();
    const double v0 = s.v_knots().start(), v1 = s.v_knots().end();
    const Vec2 corner[4] = {{{u0, v0}}, {{u1, v0}}, {{u1, v1}}, {{u0, v1}}};
    std::vector<Use> loop;
    for (int side = 0; side < 4; ++side) {
        const Curve3 c = side_curve(s, static_cast<Side>(side));
        // Sides run along increasing parameter; the loop walks vmax and umin backwards.
        const int use_sense = side < 2 ? 1 : -1;
        const Vec2 a = use_sense > 0 ? corner[side] : corner[(side + 1) % 4];
        const Vec2 b = use_sense > 0 ? corner[(side + 1) % 4] : corner[side];
        const std::string label = side_names ? side_names[side] : "";
        // A side collapsed to one point (its control row coincides) is degenerate.
        bool collapsed = true;
        for (const auto& p : c.poles()) collapsed = collapsed && distance(p, c.poles().front()) <= m_.tolerance;
        const int e = collapsed ? degenerate_edge(c.poles().front(), c.start(), c.end(), label) : edge(c, label);
        loop.push_back({e, use_sense, line_pcurve(a, b, c.start(), c.end())});
    }
    return loop;
}

int ModelBuilder::face(const NurbsSurface& s, int sense, std::vector<std::vector<Use>> loops, const std::string& name) {
    Face f;
    f.surface = s;
    f.sense = sense;
    f.name = name;
    const int fi = static_cast<int>(m_.faces.size());
    for (auto& uses : loops) {
        Loop loop;
        loop.face = fi;
        const int li = static_cast<int>(m_.loops.size());
        for (auto& u : uses) {
            Coedge c;
            c.edge = u.edge;
            c.sense = u.sense;
            c.pcurve = std::move(u.pcurve);
            c.loop = li;
            c.face = fi;
            loop.coedges.push_back(static_cast<int>(m_.coedges.size()));
            m_.coedges.push_back(std::move(c));
        }
        f.loops.push_back(li);
        m_.loops.push_back(std::move(loop));
    }
    m_.faces.push_back(std::move(f));
    return fi;
}

Model ModelBuilder::finish() {
    if (auto p = finalize_model(m_)) throw std::logic_error("primitive is invalid at " + p->where + ": " + p->what);
    return m_;
}

}  // namespace capmesh::nurbs
