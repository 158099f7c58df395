// Global B-spline interpolation (The NURBS Book, section 9.2.1): the
// non-rational curve of a given degree through points at given parameters,
// with knots by averaging. Used where a model is made from computed curves
// (intersections), so its edges and pcurves share one parametrization.
#pragma once

#include "nurbs_curve.h"

#include <vector>

namespace capmesh::nurbs {

// The curve C with C(t[k]) = points[k]; t strictly increasing, at least
// degree + 1 points. Throws std::invalid_argument otherwise.
template <size_t D>
NurbsCurve<D> interpolate_curve(const std::vector<double>& t, const std::vector<Vec<D>>& points, int degree = 3);

}  // namespace capmesh::nurbs
