#include "nurbs_surface.h"

#include "curvature.h"

#include <algorithm>
#include <sstream>

namespace capmesh::nurbs {

NurbsSurface::NurbsSurface(KnotVector u, KnotVector v, std::vector<Vec3> poles, std::vector<double> weights)
    : u_(std::move(u)), v_(std::move(v)), poles_(std::move(poles)), weights_(std::move(weights)) {
    // The weighted net (w P, w), once: every evaluation sums it.
    homogeneous_.resize(poles_.size());
    for (size_t i = 0; i < poles_.size(); ++i) {
        const double w = weights_.empty() ? 1.0 : (i < weights_.size() ? weights_[i] : 1.0);
        homogeneous_[i] = {poles_[i][0] * w, poles_[i][1] * w, poles_[i][2] * w, w};
    }
    // The net's box, once: every projection scales its tolerances by it.
    for (int c = 0; c < 3; ++c) {
        control_box_[static_cast<size_t>(c)] = 1e300;
        control_box_[static_cast<size_t>(c) + 3] = -1e300;
    }
    for (const auto& p : poles_)
        for (size_t c = 0; c < 3; ++c) {
            control_box_[c] = std::min(control_box_[c], p[c]);
            control_box_[c + 3] = std::max(control_box_[c + 3], p[c]);
        }
}

MaybeProblem NurbsSurface::validate() const {
    std::ostringstream why;
    // Knot problems come as "/knots/i" or "/degree": add the direction index.
    auto in_direction = [](Problem k, int dir, const char* name) {
        const std::string head = k.where.rfind("/knots", 0) == 0 ? "/knots" : "/degree";
        k.where = head + "/" + std::to_string(dir) + k.where.substr(head.size());
        k.what = std::string(name) + ": " + k.what;
        return k;
    };
    if (auto k = u_.validate()) return in_direction(*k, 0, "u");
    if (auto k = v_.validate()) return in_direction(*k, 1, "v");
    auto at = [&](size_t index) { return "/" + std::to_string(index / nv()) + "/" + std::to_string(index % nv()); };
    const size_t count = static_cast<size_t>(nu()) * static_cast<size_t>(nv());
    if (poles_.size() != count) {
        why << "the knot vectors are for " << nu() << " x " << nv() << " = " << count << " poles, but "
            << poles_.size() << " are given";
        return Problem{"/poles", why.str()};
    }
    for (size_t i = 0; i < poles_.size(); ++i)
        if (!is_finite(poles_[i])) {
            why << "pole " << at(i) << " has a NaN or infinite coordinate";
            return Problem{"/poles" + at(i), why.str()};
        }
    if (!weights_.empty()) {
        if (weights_.size() != count) {
            why << "there are " << weights_.size() << " weights for " << count << " poles";
            return Problem{"/weights", why.str()};
        }
        for (size_t i = 0; i < weights_.size(); ++i)
            if (!(weights_[i] > 0) || !std::isfinite(weights_[i])) {
                why << "weight " << at(i) << " (" << weights_[i] << ") is not a positive finite number";
                return Problem{"/weights" + at(i), why.str()};
            }
    }
    auto same = [&](int i0, int j0, int i1, int j1) {
        return pole(i0, j0) == pole(i1, j1) && weight(i0, j0) == weight(i1, j1);
    };
    if (u_.periodic()) {
        const int p = u_.degree();
        for (int i = 0; i < p; ++i)
            for (int j = 0; j < nv(); ++j)
                if (!same(i, j, nu() - p + i, j)) {
                    why << "a surface periodic in u repeats its first " << p << " pole rows at the end: row "
                        << nu() - p + i << " differs from row " << i;
                    return Problem{"/poles/" + std::to_string(nu() - p + i), why.str()};
                }
    }
    if (v_.periodic()) {
        const int p = v_.degree();
        for (int j = 0; j < p; ++j)
            for (int i = 0; i < nu(); ++i)
                if (!same(i, j, i, nv() - p + j)) {
                    why << "a surface periodic in v repeats its first " << p << " pole columns at the end: column "
                        << nv() - p + j << " differs from column " << j;
                    return Problem{"/poles/" + std::to_string(i) + "/" + std::to_string(nv() - p + j), why.str()};
                }
    }
    return std::nullopt;
}

void NurbsSurface::control_box(double box[6]) const { std::copy(control_box_.begin(), control_box_.end(), box); }

PrincipalCurvatures principal_curvatures(const SurfaceDerivatives& d) {
    const auto k = kernel_support::principal_curvatures({d.p.v, d.du.v, d.dv.v, d.duu.v, d.duv.v, d.dvv.v});
    PrincipalCurvatures pc;
    pc.k1 = k.k1;
    pc.k2 = k.k2;
    pc.dir1 = Vec3{k.dir1};
    pc.dir2 = Vec3{k.dir2};
    pc.valid = k.valid;
    return pc;
}

}  // namespace capmesh::nurbs
