#include "geom/kernel_view.h"

#include <cmath>
#include <cstdio>

namespace capmesh {

void KernelView::fail(capmesh_status status, const char* call, int32_t index, double at, double at2) const {
    std::string what = std::string("kernel ") + call;
    char buffer[96];
    if (index >= 0) {
        std::snprintf(buffer, sizeof buffer, "(%d", static_cast<int>(index));
        what += buffer;
        if (!std::isnan(at)) {
            std::snprintf(buffer, sizeof buffer, ", %.17g", at);
            what += buffer;
        }
        if (!std::isnan(at2)) {
            std::snprintf(buffer, sizeof buffer, ", %.17g", at2);
            what += buffer;
        }
        what += ")";
    }
    std::snprintf(buffer, sizeof buffer, " failed (status %d)", static_cast<int>(status));
    what += buffer;
    const char* why = k_.last_error ? k_.last_error() : nullptr;
    if (why && *why) what += std::string(": ") + why;
    throw KernelFailure(what, status);
}

double KernelView::diagonal() const {
    const auto i = info();
    return std::sqrt(std::pow(i.bbox[3] - i.bbox[0], 2) + std::pow(i.bbox[4] - i.bbox[1], 2) + std::pow(i.bbox[5] - i.bbox[2], 2));
}

const char* geometry_type_name(capmesh_geometry_type t) {
    static const char* names[] = {"other",      "plane",     "cylinder", "cone",   "sphere", "torus",   "bspline",
                                  "revolution", "extrusion", "offset",   "line",   "circle", "ellipse", "none"};
    return t >= 0 && t <= CAPMESH_GEOM_NONE ? names[t] : "unknown";
}

const char* singularity_kind_name(capmesh_singularity_kind k) {
    switch (k) {
        case CAPMESH_SING_DEGENERATE_EDGE: return "degenerate-edge";
        case CAPMESH_SING_COLLAPSED_SIDE: return "collapsed-side";
        case CAPMESH_SING_COLLAPSED_POINT: return "collapsed-point";
        default: return "unknown";
    }
}

const char* side_name(int32_t side) {
    switch (side) {
        case CAPMESH_SIDE_UMIN: return "umin";
        case CAPMESH_SIDE_UMAX: return "umax";
        case CAPMESH_SIDE_VMIN: return "vmin";
        case CAPMESH_SIDE_VMAX: return "vmax";
        default: return "";
    }
}

}  // namespace capmesh
