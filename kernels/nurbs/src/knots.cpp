#include "knots.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace capmesh::nurbs {

KnotVector::KnotVector(int degree, std::vector<double> knots, int pole_count, bool periodic)
    : p_(degree), n_(pole_count), periodic_(periodic), u_(std::move(knots)) {
    // 1 / (u[s+r+1] - u[s+1-j+r]) for each span s, 1 <= j <= p, r < j: the
    // knot differences A2.3 divides by depend on the span only. An invalid
    // vector (validate() refuses it before any evaluation) gets none.
    const int per_span = p_ * (p_ + 1) / 2;
    if (p_ < 1 || p_ > kMaxDegree || n_ < p_ + 1 || u_.size() != static_cast<size_t>(n_ + p_ + 1)) return;
    inverse_differences_.assign(static_cast<size_t>((n_ - p_) * per_span), 0.0);
    for (int s = p_; s < n_; ++s) {
        double* inv = &inverse_differences_[static_cast<size_t>((s - p_) * per_span)];
        for (int j = 1; j <= p_; ++j)
            for (int r = 0; r < j; ++r) {
                const double d = u_[static_cast<size_t>(s + r + 1)] - u_[static_cast<size_t>(s + 1 - j + r)];
                inv[j * (j - 1) / 2 + r] = d > 0 ? 1 / d : 0.0;
            }
    }
}

MaybeProblem KnotVector::validate() const {
    std::ostringstream why;
    std::string where = "/knots";
    if (p_ < 1 || p_ > kMaxDegree) {
        why << "degree " << p_ << " is outside the supported range 1.." << kMaxDegree;
        return Problem{"/degree", why.str()};
    }
    if (n_ < p_ + 1) {
        why << "a degree-" << p_ << " spline needs at least " << p_ + 1 << " poles, got " << n_;
        return Problem{where, why.str()};
    }
    if (static_cast<int>(u_.size()) != n_ + p_ + 1) {
        why << "wrong number of knots: " << n_ << " poles of degree " << p_ << " need " << n_ + p_ + 1
            << " knots, got " << u_.size();
        return Problem{where, why.str()};
    }
    for (size_t i = 0; i < u_.size(); ++i) {
        if (!std::isfinite(u_[i])) {
            why << "knot " << i << " is not a finite number";
            return Problem{where + "/" + std::to_string(i), why.str()};
        }
        if (i > 0 && u_[i] < u_[i - 1]) {
            why << "knots are not non-decreasing: knot " << i << " (" << u_[i] << ") is smaller than knot " << i - 1
                << " (" << u_[i - 1] << ")";
            return Problem{where + "/" + std::to_string(i), why.str()};
        }
    }
    if (!(end() > start())) {
        why << "the parameter domain [knot " << p_ << ", knot " << n_ << "] is empty";
        return Problem{where, why.str()};
    }
    // Interior multiplicity above the degree would split the spline in two.
    for (int i = p_ + 1; i < n_;) {
        int j = i;
        while (j + 1 < n_ && u_[j + 1] == u_[i]) ++j;
        if (j - i + 1 > p_) {
            why << "interior knot " << u_[i] << " has multiplicity " << j - i + 1 << ", more than the degree " << p_;
            return Problem{where + "/" + std::to_string(i), why.str()};
        }
        i = j + 1;
    }
    if (periodic_) {
        // The knot intervals must repeat with the period over the wrapped part.
        const double T = period();
        for (int i = 0; i < 2 * p_; ++i) {
            const double a = u_[i + 1] - u_[i], b = u_[n_ - p_ + i + 1] - u_[n_ - p_ + i];
            if (std::abs(a - b) > 1e-12 * std::max(1.0, std::abs(T))) {
                why << "periodic knots must repeat with the period: interval " << i << " is " << a
                    << " but interval " << n_ - p_ + i << " is " << b;
                return Problem{where, why.str()};
            }
        }
    }
    return std::nullopt;
}

double KnotVector::to_domain(double t) const {
    const double a = start(), b = end();
    if (periodic_) {
        if (t < a || t > b) {
            const double T = b - a;
            t = a + std::fmod(t - a, T);
            if (t < a) t += T;
        }
        return t;
    }
    return std::clamp(t, a, b);
}

std::vector<double> KnotVector::breaks() const {
    std::vector<double> b;
    for (int i = p_; i <= n_; ++i)
        if (b.empty() || u_[i] > b.back()) b.push_back(u_[i]);
    return b;
}

}  // namespace capmesh::nurbs
