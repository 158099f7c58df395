// Where a surface enters a body: the curve on which a lifting surface is cut
// by the body it is joined to, as one edge with a pcurve on each face (no
// OpenCASCADE: the intersection is marched along the surface, interpolated by
// B-splines and projected onto the body).
#pragma once

#include "nurbs_curve.h"
#include "nurbs_surface.h"
#include "projection.h"

#include <functional>

namespace capmesh::nurbs {

// The intersection as three curves on one parameter t = u of the cut
// surface, t in [u0, u1]: curve(t) = s(on_surface(t)) = body(on_body(t))
// within `tolerance`.
struct SurfaceCut {
    Curve3 curve;
    Curve2 on_surface;  // (u, v*(u)) on the cut surface
    Curve2 on_body;     // on the body's surface
    double v_start = 0, v_end = 0;  // v* at u0 and at u1
};

// `inside(p)` is negative inside the body and positive outside. Along every
// iso-u line of `s` it must change sign exactly once between v0 (inside) and
// v1 (outside); the body surface, restricted to `body_box`, must carry the
// crossing. Throws std::invalid_argument saying which condition fails.
SurfaceCut cut_surface(const NurbsSurface& s, const std::function<double(const Vec3&)>& inside, const NurbsSurface& body,
                       const ParamBox& body_box, double tolerance);

}  // namespace capmesh::nurbs
