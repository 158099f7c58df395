// Closest-point projection onto NURBS surfaces and curves.
//
// Damped Newton (Levenberg-Marquardt) on f = |S(u,v) - q|^2 / 2 with the full
// Hessian, started from the seed when there is one; then, if that did not
// reach a stationary point as close as the best sample, from the best points of
// a sampling grid (one per knot span and more), and finally on a finer grid
// around the best. The damping keeps the step well defined where the Jacobian
// is singular (collapsed control rows), so it converges at poles and apexes.
#pragma once

#include "nurbs_curve.h"
#include "nurbs_surface.h"

namespace capmesh::nurbs {

struct ParamBox {
    double u0, u1, v0, v1;
    // The surface closes on itself across the box in that direction (a seam):
    // parameters wrap instead of being clamped, and the seed picks the side.
    bool closed_u = false, closed_v = false;
};

struct SurfaceProjection {
    double u = 0, v = 0;
    Vec3 p;
    double distance = 0;
};

// The closest point of `s` restricted to `box` (inside the surface's domain).
// In a periodic direction the box may span one period; `seed` (nullable)
// chooses the side of the seam when the answer lies on it.
SurfaceProjection project_to_surface(const NurbsSurface& s, const Vec3& q, const double* seed, const ParamBox& box);

// The foot point of q reached by descent from `seed` (not null): a local
// closest point inside the box, on the seed's part of the surface. Where the
// descent ends on a side of the box instead, project_to_surface's answer.
SurfaceProjection project_near_seed(const NurbsSurface& s, const Vec3& q, const double seed[2], const ParamBox& box);

struct CurveProjection {
    double t = 0;
    Vec3 p;
    double distance = 0;
};

CurveProjection project_to_curve(const Curve3& c, const Vec3& q, const double* seed, double t0, double t1);

}  // namespace capmesh::nurbs
