// The OpenCASCADE kernel's face evaluator: B-spline faces through capmesh's
// NURBS code agree with OCC's own evaluation, wrap periodic directions as OCC
// does, and leave OCC everything outside the B-spline's domain.
#include "occ_surface.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepTools.hxx>
#include <Geom_BSplineSurface.hxx>
#include <STEPControl_Reader.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <gp_Trsf.hxx>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

using capmesh::occ::FaceSurface;
namespace ks = capmesh::kernel_support;
namespace fs = std::filesystem;

namespace {

ks::SurfacePoint2 occ_d2(BRepAdaptor_Surface& s, double u, double v) {
    gp_Pnt p;
    gp_Vec du, dv, duu, dvv, duv;
    s.D2(u, v, p, du, dv, duu, dvv, duv);
    auto c = [](const gp_XYZ& x) { return ks::P3{x.X(), x.Y(), x.Z()}; };
    return {c(p.XYZ()), c(du.XYZ()), c(dv.XYZ()), c(duu.XYZ()), c(duv.XYZ()), c(dvv.XYZ())};
}

double distance(const ks::P3& a, const ks::P3& b) { return std::sqrt(2 * ks::half_sq3(a, b)); }

// The largest difference between the two evaluations over all six
// quantities, each relative to the OCC value's size plus `extent`.
double worst_difference(const ks::SurfacePoint2& a, const ks::SurfacePoint2& b, double extent) {
    const ks::P3 ours[6] = {a.p, a.du, a.dv, a.duu, a.duv, a.dvv}, theirs[6] = {b.p, b.du, b.dv, b.duu, b.duv, b.dvv};
    double worst = 0;
    for (int i = 0; i < 6; ++i)
        worst = std::max(worst, distance(ours[i], theirs[i]) / (std::sqrt(ks::dot3(theirs[i], theirs[i])) + extent));
    return worst;
}

// A rational bicubic surface, periodic in u (a wavy closed tube), as a face
// with its natural bounds, then placed by a rotation and a translation (OCC
// forbids scaled locations on shapes): the location must reach the poles.
TopoDS_Face periodic_tube() {
    const int nu = 6, nv = 4;
    TColgp_Array2OfPnt poles(1, nu, 1, nv);
    TColStd_Array2OfReal weights(1, nu, 1, nv);
    for (int i = 1; i <= nu; ++i)
        for (int j = 1; j <= nv; ++j) {
            const double a = 2 * M_PI * (i - 1) / nu, r = 2 + 0.3 * std::sin(3.0 * i + j);
            poles.SetValue(i, j, gp_Pnt(r * std::cos(a), r * std::sin(a), 1.5 * (j - 1) + 0.2 * std::cos(a)));
            weights.SetValue(i, j, 1 + 0.25 * ((i + j) % 3));
        }
    TColStd_Array1OfReal uk(1, nu + 1), vk(1, 2);
    TColStd_Array1OfInteger um(1, nu + 1), vm(1, 2);
    for (int i = 1; i <= nu + 1; ++i) uk.SetValue(i, 0.7 * (i - 1) + 0.05 * (i % 2)), um.SetValue(i, 1);
    vk.SetValue(1, -1), vk.SetValue(2, 2), vm.SetValue(1, 4), vm.SetValue(2, 4);
    const Handle(Geom_BSplineSurface) s = new Geom_BSplineSurface(poles, weights, uk, vk, um, vm, 3, 3, true, false);
    const TopoDS_Face face = BRepBuilderAPI_MakeFace(s, 1e-7);
    gp_Trsf turn, shift;
    turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 1, 0.5)), 0.8);
    shift.SetTranslation(gp_Vec(10, -4, 3));
    return TopoDS::Face(face.Moved(TopLoc_Location(shift * turn)));
}

}  // namespace

TEST_CASE("occ: a placed periodic rational B-spline face evaluates through capmesh's NURBS code as OCC evaluates it",
          "[smoke][occ]") {
    const TopoDS_Face face = periodic_tube();
    double box[4];
    BRepTools::UVBounds(face, box[0], box[1], box[2], box[3]);
    FaceSurface ours(face, box, true);
    REQUIRE(ours.native());
    BRepAdaptor_Surface theirs(face, Standard_False);
    const double period = box[1] - box[0];
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(box[0] - 2.5 * period, box[1] + 2.5 * period), v(box[2], box[3]);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const double a = u(random), b = v(random);
        worst = std::max(worst, worst_difference(ours.d2(a, b), occ_d2(theirs, a, b), 1.0));
        const ks::SurfacePoint2 first = ours.d1(a, b), second = ours.d2(a, b);
        CHECK(distance(first.du, second.du) == 0);
        CHECK(distance(ours.point(a, b), second.p) <= 1e-12);
    }
    CHECK(worst < 1e-10);
    // Past the ends of v the surface is not periodic: OCC extrapolates the
    // end spans there, and the evaluator hands those points to OCC.
    for (double b : {box[2] - 0.5, box[3] + 0.3}) {
        const double a = box[0] + 0.3 * period;
        CHECK(worst_difference(ours.d2(a, b), occ_d2(theirs, a, b), 1.0) == 0);
    }
}

TEST_CASE("occ: B-spline faces of the STEP exports are all evaluated natively, and agree with OCC", "[smoke][occ]") {
    int bspline_faces = 0, native_faces = 0;
    for (const char* name : {"sphere", "cone", "torus", "blade", "fighter"}) {
        const fs::path file = fs::path(CAPMESH_SOURCE_DIR) / "examples/models/step" / (std::string(name) + ".step");
        STEPControl_Reader reader;
        REQUIRE(reader.ReadFile(file.string().c_str()) == IFSelect_RetDone);
        reader.TransferRoots();
        for (TopExp_Explorer x(reader.OneShape(), TopAbs_FACE); x.More(); x.Next()) {
            const TopoDS_Face face = TopoDS::Face(x.Current());
            double box[4];
            BRepTools::UVBounds(face, box[0], box[1], box[2], box[3]);
            BRepAdaptor_Surface theirs(face, Standard_False);
            if (theirs.GetType() != GeomAbs_BSplineSurface) continue;
            ++bspline_faces;
            FaceSurface ours(face, box, true);
            native_faces += ours.native();
            CHECK_FALSE(FaceSurface(face, box, false).native());
            double worst = 0;
            for (int i = 0; i <= 10; ++i)
                for (int j = 0; j <= 10; ++j) {
                    const double a = box[0] + (box[1] - box[0]) * (i + 0.37) / 11.0;
                    const double b = box[2] + (box[3] - box[2]) * (j + 0.61) / 11.0;
                    worst = std::max(worst, worst_difference(ours.d2(a, b), occ_d2(theirs, a, b), 1.0));
                }
            INFO(name);
            CHECK(worst < 1e-10);
        }
    }
    CHECK(bspline_faces >= 5);
    CHECK(native_faces == bspline_faces);
}
