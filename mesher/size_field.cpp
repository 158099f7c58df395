#include "size_field.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace capmesh::mesher {

namespace {
Eigen::Matrix3d to_eigen(const Metric3& m) {
    Eigen::Matrix3d e;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) e(i, j) = m[static_cast<size_t>(3 * i + j)];
    return 0.5 * (e + e.transpose());
}
Metric3 from_eigen(const Eigen::Matrix3d& e) {
    Metric3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[static_cast<size_t>(3 * i + j)] = 0.5 * (e(i, j) + e(j, i));
    return m;
}
}  // namespace

Metric3 isotropic(double h) {
    const double l = 1 / (h * h);
    return {l, 0, 0, 0, l, 0, 0, 0, l};
}

Metric3 intersect(const Metric3& a, const Metric3& b) {
    // Simultaneous reduction: the generalized eigenvectors P of (B, A) make
    // both diagonal; in that basis take the larger of the two eigenvalues.
    const Eigen::Matrix3d A = to_eigen(a), B = to_eigen(b);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> solver(B, A);
    if (solver.info() != Eigen::Success) return a;
    const Eigen::Matrix3d P = solver.eigenvectors();
    Eigen::Vector3d lambda;
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d p = P.col(i);
        lambda(i) = std::max(p.dot(A * p), p.dot(B * p));
    }
    const Eigen::Matrix3d Pinv = P.inverse();
    return from_eigen(Pinv.transpose() * lambda.asDiagonal() * Pinv);
}

double size_along(const Metric3& m, const double d[3]) {
    const Eigen::Vector3d v(d[0], d[1], d[2]);
    const double q = v.dot(to_eigen(m) * v);
    const double n2 = v.squaredNorm();
    return q > 0 ? std::sqrt(n2 / q) : INFINITY;
}

SizeField::SizeField(SizeOptions o, double diag) : o_(std::move(o)) {
    if (!(o_.h > 0)) o_.h = diag / 50;
    if (!(o_.h_min > 0)) o_.h_min = o_.h / 100;
    if (!(o_.h_max > 0)) {
        o_.h_max = o_.h;
        for (const auto& [id, h] : o_.face_h) o_.h_max = std::max(o_.h_max, h);
        for (const auto& [id, h] : o_.edge_h) o_.h_max = std::max(o_.h_max, h);
    }
}

double SizeField::base(int face, int edge) const {
    double h = o_.h;
    if (auto it = o_.face_h.find(face); face >= 0 && it != o_.face_h.end()) h = it->second;
    if (auto it = o_.edge_h.find(edge); edge >= 0 && it != o_.edge_h.end()) h = it->second;
    return h;
}

double SizeField::curvature_size(double kappa) const {
    kappa = std::abs(kappa);
    if (!(kappa > 0)) return INFINITY;
    double h = INFINITY;
    // A chord of length h on a circle of radius r deviates by r - sqrt(r^2 - h^2/4) ~ h^2 kappa / 8.
    if (o_.chordal_tolerance > 0) h = std::min(h, std::sqrt(8 * o_.chordal_tolerance / kappa));
    if (o_.max_angle_deg > 0) h = std::min(h, o_.max_angle_deg * M_PI / 180 / kappa);
    return h;
}

Metric3 SizeField::metric(int face, int edge, const double p[3], const capmesh_curvature* k) const {
    Metric3 m = isotropic(base(face, edge));
    if (k && (o_.chordal_tolerance > 0 || o_.max_angle_deg > 0)) {
        // Eq. 12 in 3D: eigenvalues 1/h(k_i)^2 along the principal
        // directions, and the loosest size along the normal (it drops out
        // once restricted to the tangent plane).
        const Eigen::Vector3d d1(k->dir1[0], k->dir1[1], k->dir1[2]), d2(k->dir2[0], k->dir2[1], k->dir2[2]);
        const Eigen::Vector3d n = d1.cross(d2).normalized();
        const double l1 = 1 / std::pow(std::min(curvature_size(k->k1), o_.h_max), 2);
        const double l2 = 1 / std::pow(std::min(curvature_size(k->k2), o_.h_max), 2);
        const double ln = 1 / (o_.h_max * o_.h_max);
        const Eigen::Matrix3d c = l1 * d1 * d1.transpose() + l2 * d2 * d2.transpose() + ln * n * n.transpose();
        if (c.allFinite()) m = intersect(m, from_eigen(c));
    }
    if (o_.metric) m = intersect(m, *o_.metric);
    for (const auto& box : o_.boxes) {
        bool inside = true;
        for (int c = 0; c < 3; ++c) inside = inside && p[c] >= box.lo[c] && p[c] <= box.hi[c];
        if (inside) m = intersect(m, box.metric);
    }
    return m;
}

double SizeField::tangent_size(int face, int edge, const double p[3], const capmesh_curvature* k, const double t1[3],
                               const double t2[3]) const {
    const Eigen::Matrix3d M = to_eigen(metric(face, edge, p, k));
    Eigen::Vector3d a(t1[0], t1[1], t1[2]), b(t2[0], t2[1], t2[2]);
    double h = o_.h_max;
    if (a.norm() > 0 && b.norm() > 0) {
        a.normalize();
        b = (b - b.dot(a) * a);
        if (b.norm() > 1e-12) {
            b.normalize();
            Eigen::Matrix2d m2;  // eq. 11 in an orthonormal tangent basis
            m2 << a.dot(M * a), a.dot(M * b), b.dot(M * a), b.dot(M * b);
            const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m2).eigenvalues().maxCoeff();
            if (lmax > 0) h = 1 / std::sqrt(lmax);
        }
    } else {
        h = 1 / std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M).eigenvalues().maxCoeff());
    }
    return std::clamp(h, o_.h_min, o_.h_max);
}

double SizeField::direction_size(int face, int edge, const double p[3], const capmesh_curvature* k,
                                 const double d[3]) const {
    return std::clamp(size_along(metric(face, edge, p, k), d), o_.h_min, o_.h_max);
}

}  // namespace capmesh::mesher
