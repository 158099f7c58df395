// Our NURBS curves and surfaces as OpenCASCADE's, pole for pole: the
// benchmark's STEP exporter and its evaluation timing use the same geometry.
#pragma once

#include "nurbs_curve.h"
#include "nurbs_surface.h"

#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <vector>

namespace capmesh::bench {

using namespace capmesh::nurbs;

// OCC wants distinct knots and multiplicities; ours are the flat sequence.
// A periodic sequence is given as it is (unclamped, non-periodic in OCC): the
// domain [knots[p], knots[n]] evaluates the same.
inline void split_knots(const KnotVector& k, TColStd_Array1OfReal*& values, TColStd_Array1OfInteger*& mults) {
    std::vector<double> v;
    std::vector<int> m;
    for (double x : k.knots()) {
        if (!v.empty() && x == v.back()) ++m.back();
        else v.push_back(x), m.push_back(1);
    }
    values = new TColStd_Array1OfReal(1, static_cast<int>(v.size()));
    mults = new TColStd_Array1OfInteger(1, static_cast<int>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) {
        values->SetValue(static_cast<int>(i) + 1, v[i]);
        mults->SetValue(static_cast<int>(i) + 1, m[i]);
    }
}

template <int D, class Curve, class Point, class Points>
opencascade::handle<Curve> to_occ_curve(const NurbsCurve<D>& c) {
    const int n = static_cast<int>(c.poles().size());
    Points poles(1, n);
    TColStd_Array1OfReal weights(1, n);
    for (int i = 0; i < n; ++i) {
        const auto& p = c.poles()[static_cast<size_t>(i)];
        if constexpr (D == 3) poles.SetValue(i + 1, Point(p[0], p[1], p[2]));
        else poles.SetValue(i + 1, Point(p[0], p[1]));
        weights.SetValue(i + 1, c.rational() ? c.weights()[static_cast<size_t>(i)] : 1.0);
    }
    TColStd_Array1OfReal* knots = nullptr;
    TColStd_Array1OfInteger* mults = nullptr;
    split_knots(c.knots(), knots, mults);
    opencascade::handle<Curve> out = new Curve(poles, weights, *knots, *mults, c.knots().degree());
    delete knots;
    delete mults;
    return out;
}

inline opencascade::handle<Geom_BSplineSurface> to_occ_surface(const NurbsSurface& s) {
    TColgp_Array2OfPnt poles(1, s.nu(), 1, s.nv());
    TColStd_Array2OfReal weights(1, s.nu(), 1, s.nv());
    for (int i = 0; i < s.nu(); ++i)
        for (int j = 0; j < s.nv(); ++j) {
            const auto& p = s.pole(i, j);
            poles.SetValue(i + 1, j + 1, gp_Pnt(p[0], p[1], p[2]));
            weights.SetValue(i + 1, j + 1, s.weight(i, j));
        }
    TColStd_Array1OfReal *uk = nullptr, *vk = nullptr;
    TColStd_Array1OfInteger *um = nullptr, *vm = nullptr;
    split_knots(s.u_knots(), uk, um);
    split_knots(s.v_knots(), vk, vm);
    opencascade::handle<Geom_BSplineSurface> out =
        new Geom_BSplineSurface(poles, weights, *uk, *vk, *um, *vm, s.u_knots().degree(), s.v_knots().degree());
    delete uk, delete vk, delete um, delete vm;
    return out;
}

}  // namespace capmesh::bench
