// Builds B-rep models from NURBS patches whose boundaries are the sides of
// their parameter rectangles, sharing vertices and edges automatically: two
// sides with the same 3D curve become one edge (a seam when on one face), and
// a side that collapses to a point becomes a degenerate edge.
#pragma once

#include "model.h"

#include <string>
#include <vector>

namespace capmesh::nurbs {

enum Side { kVMin = 0, kUMax = 1, kVMax = 2, kUMin = 3 };  // counter-clockwise order

class ModelBuilder {
public:
    explicit ModelBuilder(double tolerance = 1e-7) { m_.tolerance = tolerance; }

    // The vertex at p, reusing one within the tolerance.
    int vertex(const Vec3& p);
    // An edge along `curve` over its whole domain, reusing an existing edge
    // with the same geometry in the same direction.
    int edge(const Curve3& curve, const std::string& name = "");
    // The same over [t0, t1] of the curve's domain.
    int edge(const Curve3& curve, double t0, double t1, const std::string& name = "");
    // A degenerate edge at p (a collapsed side) over the parameter range [t0, t1].
    int degenerate_edge(const Vec3& p, double t0, double t1, const std::string& name = "");
    // A four-sided face: its loop runs along the sides of the parameter
    // rectangle. `sense` orients it (+1: outward = du x dv). Side names label
    // the edges created for them.
    int patch_face(const NurbsSurface& s, int sense, const std::string& name, const std::string side_names[4] = nullptr);

    // A coedge for a general loop: edge `edge` used with `sense`, at uv = pcurve(t).
    struct Use {
        int edge;
        int sense;
        Curve2 pcurve;
    };
    int face(const NurbsSurface& s, int sense, std::vector<std::vector<Use>> loops, const std::string& name);
    // The loop along the sides of the parameter rectangle, as patch_face makes it.
    std::vector<Use> patch_loop(const NurbsSurface& s, const std::string side_names[4] = nullptr);

    Model& model() { return m_; }
    // Finalizes and returns the model; throws std::logic_error if it is invalid
    // (a bug in a primitive, never bad user input).
    Model finish();

private:
    Model m_;
};

// Helpers to build geometry.
Curve3 side_curve(const NurbsSurface& s, Side side);
Curve2 line_pcurve(const Vec2& a, const Vec2& b, double t0, double t1);
KnotVector clamped_uniform(int degree, int poles, double t0 = 0, double t1 = 1);

}  // namespace capmesh::nurbs
