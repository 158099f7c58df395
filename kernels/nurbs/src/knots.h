// Knot vectors and B-spline basis functions (The NURBS Book, A2.1 and A2.3).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace capmesh::nurbs {

// A validation failure: `where` is a JSON pointer relative to the object that
// was validated ("/knots/4"), `what` says what is wrong there.
struct Problem {
    std::string where;
    std::string what;
};
using MaybeProblem = std::optional<Problem>;

// Highest degree evaluated; higher degrees are refused by validation.
inline constexpr int kMaxDegree = 31;

// Values and derivatives of the p+1 non-zero basis functions at one parameter:
// ders[k][j] is the k-th derivative of N_{span-p+j, p}.
struct BasisDerivatives {
    int span = 0;
    std::array<std::array<double, kMaxDegree + 1>, 3> ders;  // rows above the order asked are not set
};

class KnotVector {
public:
    KnotVector() = default;
    // `knots` has pole_count + degree + 1 entries. `periodic` means the pole
    // sequence wraps (the last `degree` poles repeat the first) so evaluation
    // outside the domain wraps by the period.
    KnotVector(int degree, std::vector<double> knots, int pole_count, bool periodic);

    // Nothing when valid, else where (under "/knots", "/degree") and why.
    MaybeProblem validate() const;

    int degree() const { return p_; }
    int pole_count() const { return n_; }
    bool periodic() const { return periodic_; }
    const std::vector<double>& knots() const { return u_; }
    double start() const { return u_[p_]; }
    double end() const { return u_[n_]; }
    double period() const { return end() - start(); }

    // Brings t into the domain: wrapped when periodic, else clamped.
    double to_domain(double t) const;
    // The span index s with knots[s] <= t < knots[s+1], s in [p, n-1] (A2.1).
    int find_span(double t) const;
    // Basis values and derivatives up to `order` (<= 2) at t in the domain (A2.3).
    void basis(double t, int order, BasisDerivatives& out) const;

    // Distinct knot values inside the domain, ends included: the parameter
    // breaks where the curve may lose smoothness.
    std::vector<double> breaks() const;

private:
    int p_ = 0;
    int n_ = 0;
    bool periodic_ = false;
    std::vector<double> u_;
    std::vector<double> inverse_differences_;  // per span, for basis()
};

}  // namespace capmesh::nurbs
