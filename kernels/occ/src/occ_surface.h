// A face's surface as the kernel evaluates it. OpenCASCADE's adaptor always;
// for a B-spline surface also capmesh's NURBS evaluator on the same poles,
// knots and weights (the face's location applied to the poles), which
// bench/eval-speed measures at 3.5-4.5 times GeomAdaptor_Surface's D1 and D2
// on rational patches. The two are compared at construction on a grid over
// the face: a surface where they differ by more than rounding is left to OCC.
// Points outside the B-spline's parameter domain (OCC extrapolates a
// non-periodic surface there) go to OCC too. One object per thread.
#pragma once

#include "surface_descent.h"

#include <BRepAdaptor_Surface.hxx>
#include <TopoDS_Face.hxx>

#include <memory>

namespace capmesh::nurbs {
class NurbsSurface;
}

namespace capmesh::occ {

class FaceSurface {
public:
    // `box`: the face's uv bounds (u0, u1, v0, v1), where the check samples.
    FaceSurface(const TopoDS_Face& face, const double box[4], bool native_bsplines);
    ~FaceSurface();
    FaceSurface(const FaceSurface&) = delete;
    FaceSurface& operator=(const FaceSurface&) = delete;

    // For what only OCC offers (types, bounds, ShapeAnalysis); not for points.
    BRepAdaptor_Surface& adaptor() { return adaptor_; }
    // True when points are evaluated by capmesh's NURBS code.
    bool native() const { return native_ != nullptr; }

    kernel_support::P3 point(double u, double v);
    // Position and first derivatives; second ones are left unset.
    kernel_support::SurfacePoint2 d1(double u, double v);
    kernel_support::SurfacePoint2 d2(double u, double v);

private:
    // Wraps periodic directions into the B-spline's domain; false outside it.
    bool in_domain(double& u, double& v) const;
    kernel_support::SurfacePoint2 occ_d2(double u, double v);

    BRepAdaptor_Surface adaptor_;
    std::unique_ptr<nurbs::NurbsSurface> native_;
    double u0_ = 0, u1_ = 0, v0_ = 0, v1_ = 0;  // the B-spline's parameter domain
    bool periodic_u_ = false, periodic_v_ = false;
};

}  // namespace capmesh::occ
