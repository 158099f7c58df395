// Robust geometric predicates in the parametric plane. orient2d is exact (a
// floating-point filter, then exact expansion arithmetic after Shewchuk);
// incircle is filtered and falls back to long double, which only affects the
// choice of Delaunay swaps, never the validity of a mesh.
#pragma once

namespace capmesh::mesher {

// Sign of the area of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 exactly collinear.
int orient2d(const double a[2], const double b[2], const double c[2]);

// The same, as a double with the right sign (the exact value when it is 0).
double orient2d_value(const double a[2], const double b[2], const double c[2]);

// +1 when d lies inside the circle through the counter-clockwise a, b, c; -1 outside; 0 on it.
int incircle(const double a[2], const double b[2], const double c[2], const double d[2]);

}  // namespace capmesh::mesher
