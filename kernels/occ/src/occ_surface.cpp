#include "occ_surface.h"

#include "nurbs_surface.h"

#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <cmath>
#include <vector>

namespace capmesh::occ {

namespace ks = capmesh::kernel_support;

namespace {

ks::P3 to_p3(const gp_XYZ& x) { return {x.X(), x.Y(), x.Z()}; }
ks::P3 to_p3(const nurbs::Vec3& x) { return {x[0], x[1], x[2]}; }

nurbs::KnotVector flat_knots(const TColStd_Array1OfReal& k, int degree, int poles) {
    std::vector<double> knots;
    knots.reserve(static_cast<size_t>(k.Length()));
    for (int i = k.Lower(); i <= k.Upper(); ++i) knots.push_back(k(i));
    return nurbs::KnotVector(degree, std::move(knots), poles, false);
}

// The same surface in capmesh's form, in the face's placement. A periodic
// direction is made non-periodic first (OCC inserts the knots: the same
// surface over one period), and in_domain() wraps parameters into it.
std::unique_ptr<nurbs::NurbsSurface> convert(Handle(Geom_BSplineSurface) s, const gp_Trsf& placement) {
    if (s->IsUPeriodic() || s->IsVPeriodic()) {
        s = Handle(Geom_BSplineSurface)::DownCast(s->Copy());
        if (s->IsUPeriodic()) s->SetUNotPeriodic();
        if (s->IsVPeriodic()) s->SetVNotPeriodic();
    }
    const int nu = s->NbUPoles(), nv = s->NbVPoles();
    if (s->UDegree() > nurbs::kMaxDegree || s->VDegree() > nurbs::kMaxDegree) return nullptr;
    nurbs::KnotVector u = flat_knots(s->UKnotSequence(), s->UDegree(), nu);
    nurbs::KnotVector v = flat_knots(s->VKnotSequence(), s->VDegree(), nv);
    if (u.validate() || v.validate()) return nullptr;
    const bool rational = s->IsURational() || s->IsVRational();
    std::vector<nurbs::Vec3> poles;
    std::vector<double> weights;
    poles.reserve(static_cast<size_t>(nu) * static_cast<size_t>(nv));
    for (int i = 1; i <= nu; ++i)
        for (int j = 1; j <= nv; ++j) {
            gp_Pnt p = s->Pole(i, j);
            p.Transform(placement);
            poles.push_back(nurbs::Vec3{{p.X(), p.Y(), p.Z()}});
            if (rational) weights.push_back(s->Weight(i, j));
        }
    auto out = std::make_unique<nurbs::NurbsSurface>(std::move(u), std::move(v), std::move(poles), std::move(weights));
    if (out->validate()) return nullptr;
    return out;
}

// Whether two evaluations of one point agree to rounding: each quantity to a
// part in 1e9 of its own size plus the size of the lower orders it is built
// from (a derivative that vanishes is compared against its neighbours).
bool same(const ks::SurfacePoint2& a, const ks::SurfacePoint2& b, double extent) {
    auto n = [](const ks::P3& x) { return std::sqrt(ks::dot3(x, x)); };
    auto d = [&](const ks::P3& x, const ks::P3& y) { return n(ks::sub3(x, y)); };
    const double first = n(b.du) + n(b.dv), second = n(b.duu) + n(b.duv) + n(b.dvv);
    constexpr double kRel = 1e-9;
    return d(a.p, b.p) <= kRel * extent && d(a.du, b.du) <= kRel * (first + extent) &&
           d(a.dv, b.dv) <= kRel * (first + extent) && d(a.duu, b.duu) <= kRel * (second + first + extent) &&
           d(a.duv, b.duv) <= kRel * (second + first + extent) && d(a.dvv, b.dvv) <= kRel * (second + first + extent);
}

}  // namespace

FaceSurface::FaceSurface(const TopoDS_Face& face, const double box[4], bool native_bsplines)
    : adaptor_(face, Standard_False) {
    if (!native_bsplines || adaptor_.GetType() != GeomAbs_BSplineSurface) return;
    const Handle(Geom_BSplineSurface) bs = adaptor_.Surface().BSpline();
    if (bs.IsNull()) return;
    std::unique_ptr<nurbs::NurbsSurface> candidate = convert(bs, adaptor_.Trsf());
    if (!candidate) return;
    u0_ = candidate->u_knots().start(), u1_ = candidate->u_knots().end();
    v0_ = candidate->v_knots().start(), v1_ = candidate->v_knots().end();
    periodic_u_ = bs->IsUPeriodic(), periodic_v_ = bs->IsVPeriodic();
    double net[6];
    candidate->control_box(net);
    const double extent = std::hypot(net[3] - net[0], net[4] - net[1], net[5] - net[2]);
    // 7 x 7 points over the face's box, where it lies in the domain.
    constexpr int kSteps = 6;
    int compared = 0;
    for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; j <= kSteps; ++j) {
            double u = box[0] + (box[1] - box[0]) * i / kSteps, v = box[2] + (box[3] - box[2]) * j / kSteps;
            if (!in_domain(u, v)) continue;
            const nurbs::SurfaceDerivatives d = candidate->evaluate(u, v, 2);
            const ks::SurfacePoint2 ours{to_p3(d.p), to_p3(d.du), to_p3(d.dv), to_p3(d.duu), to_p3(d.duv), to_p3(d.dvv)};
            if (!same(ours, occ_d2(u, v), extent)) return;
            ++compared;
        }
    if (compared == 0) return;
    native_ = std::move(candidate);
}

FaceSurface::~FaceSurface() = default;

bool FaceSurface::in_domain(double& u, double& v) const {
    auto wrap = [](double& x, double a, double b, bool periodic) {
        if (x >= a && x <= b) return true;
        if (!periodic) return false;
        x = a + std::fmod(x - a, b - a);
        if (x < a) x += b - a;
        return x >= a && x <= b;
    };
    return wrap(u, u0_, u1_, periodic_u_) && wrap(v, v0_, v1_, periodic_v_);
}

ks::SurfacePoint2 FaceSurface::occ_d2(double u, double v) {
    gp_Pnt p;
    gp_Vec du, dv, duu, dvv, duv;
    adaptor_.D2(u, v, p, du, dv, duu, dvv, duv);
    return {to_p3(p.XYZ()), to_p3(du.XYZ()), to_p3(dv.XYZ()), to_p3(duu.XYZ()), to_p3(duv.XYZ()), to_p3(dvv.XYZ())};
}

ks::P3 FaceSurface::point(double u, double v) {
    double a = u, b = v;
    if (native_ && in_domain(a, b)) return to_p3(native_->evaluate(a, b, 0).p);
    gp_Pnt p;
    adaptor_.D0(u, v, p);
    return to_p3(p.XYZ());
}

ks::SurfacePoint2 FaceSurface::d1(double u, double v) {
    double a = u, b = v;
    if (native_ && in_domain(a, b)) {
        const nurbs::SurfaceDerivatives d = native_->evaluate(a, b, 1);
        return {to_p3(d.p), to_p3(d.du), to_p3(d.dv), {}, {}, {}};
    }
    gp_Pnt p;
    gp_Vec du, dv;
    adaptor_.D1(u, v, p, du, dv);
    return {to_p3(p.XYZ()), to_p3(du.XYZ()), to_p3(dv.XYZ()), {}, {}, {}};
}

ks::SurfacePoint2 FaceSurface::d2(double u, double v) {
    double a = u, b = v;
    if (native_ && in_domain(a, b)) {
        const nurbs::SurfaceDerivatives d = native_->evaluate(a, b, 2);
        return {to_p3(d.p), to_p3(d.du), to_p3(d.dv), to_p3(d.duu), to_p3(d.duv), to_p3(d.dvv)};
    }
    return occ_d2(u, v);
}

}  // namespace capmesh::occ
