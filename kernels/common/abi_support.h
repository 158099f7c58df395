// What every kernel plugin's C ABI needs: the thread-local last-error text,
// statuses with messages, exceptions stopped at the boundary, and the
// regularized normal and oriented curvature that the contract asks for.
#pragma once

#include "curvature.h"

#include <capmesh/kernel.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace capmesh::kernel_support {

// The text last_error() returns: per thread, and per plugin (each plugin
// library has its own copy; their symbols are not exported).
inline std::string& last_error_text() {
    thread_local std::string text;
    return text;
}

inline capmesh_status fail(capmesh_status status, std::string message) {
    last_error_text() = std::move(message);
    return status;
}

inline capmesh_status no_such(const char* what, int index, size_t count) {
    return fail(CAPMESH_BAD_INPUT,
                std::string("no ") + what + " " + std::to_string(index) + " (the model has " + std::to_string(count) + ")");
}

// The statuses of the exceptions every kernel may see; a kernel's own
// translator handles its exceptions first and falls back to this one.
inline capmesh_status standard_failure(std::exception_ptr error) noexcept {
    try {
        std::rethrow_exception(error);
    } catch (const std::invalid_argument& e) {
        return fail(CAPMESH_BAD_INPUT, e.what());
    } catch (const std::exception& e) {
        return fail(CAPMESH_FAILURE, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(CAPMESH_FAILURE, "internal error: unknown exception");
    }
}

// Runs `body`; no exception crosses the C boundary.
template <class F, class Translate>
capmesh_status guarded(F&& body, Translate&& translate) noexcept {
    try {
        return body();
    } catch (...) {
        return translate(std::current_exception());
    }
}

// Principal curvatures against the outward normal: a reversed face flips both
// signs, and so their order.
inline void write_curvature(const PrincipalCurvatures& pc, int sense, capmesh_curvature* out) {
    const bool flip = sense < 0;
    out->k1 = flip ? -pc.k2 : pc.k1;
    out->k2 = flip ? -pc.k1 : pc.k2;
    const P3& d1 = flip ? pc.dir2 : pc.dir1;
    const P3& d2 = flip ? pc.dir1 : pc.dir2;
    for (int c = 0; c < 3; ++c) {
        out->dir1[c] = d1[static_cast<size_t>(c)];
        out->dir2[c] = d2[static_cast<size_t>(c)];
    }
}

// True when du x dv is a usable normal: large against the larger tangent, so
// that a vanishing du (a collapsed row) counts as singular.
inline bool regular_normal(const P3& du, const P3& dv, P3& n) {
    n = cross3(du, dv);
    const double scale = std::pow(std::max(std::sqrt(dot3(du, du)), std::sqrt(dot3(dv, dv))), 2);
    const double len = std::sqrt(dot3(n, n));
    return len > 1e-10 * scale && len > 0;
}

// The normal at a singular point, as the average of the normals on growing
// rings of parameters around it (inside `box`): the limit the contract asks
// for. `tangents(u, v, du, dv)` evaluates the first derivatives. False when no
// ring has a tangent plane.
template <class Tangents>
bool ring_normal(const Tangents& tangents, double u, double v, const double box[4], P3& out) {
    for (double r = 1e-6; r < 0.5; r *= 4) {
        P3 sum{0, 0, 0};
        for (int k = 0; k < 16; ++k) {
            const double a = 2 * 3.14159265358979323846 * k / 16;
            const double uu = std::clamp(u + r * (box[1] - box[0]) * std::cos(a), box[0], box[1]);
            const double vv = std::clamp(v + r * (box[3] - box[2]) * std::sin(a), box[2], box[3]);
            P3 du, dv, n;
            tangents(uu, vv, du, dv);
            if (regular_normal(du, dv, n)) {
                const P3 unit = unit3(n);
                for (int c = 0; c < 3; ++c) sum[static_cast<size_t>(c)] += unit[static_cast<size_t>(c)];
            }
        }
        if (std::sqrt(dot3(sum, sum)) > 1e-3) {
            out = unit3(sum);
            return true;
        }
    }
    return false;
}

}  // namespace capmesh::kernel_support
