// Helpers shared by the NURBS kernel's unit tests.
#pragma once

#include "model_io.h"
#include "primitives.h"

#include <nlohmann/json.hpp>

#include <string>

namespace capmesh::nurbs::test {

inline Model primitive(const std::string& kind, const nlohmann::json& params = nlohmann::json::object()) {
    return make_primitive(kind, params);
}

// Central difference of f at x with step h.
template <class F>
auto central(F&& f, double x, double h) {
    return (f(x + h) - f(x - h)) / (2 * h);
}

inline double max_abs(const Vec3& a) { return std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])}); }

}  // namespace capmesh::nurbs::test
