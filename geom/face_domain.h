// A face's trimmed domain in (u, v): its loops as polygons of pcurve
// samples, each pcurve shifted onto the sheet of the periods where the one
// before it ended, so a loop drawn across a seam is one closed polygon.
#pragma once

#include "geom/kernel_view.h"

#include <array>
#include <vector>

namespace capmesh::geom {

class FaceDomain {
public:
    // `samples` points along each coedge. An evaluation the kernel fails
    // leaves the domain invalid (valid() false).
    FaceDomain(const KernelView& k, int face, int samples = 32);

    using UV = std::array<double, 2>;
    bool valid() const { return valid_; }
    // Every loop closes in uv (a loop around a period does not).
    bool closed() const { return closed_; }
    const std::vector<std::vector<UV>>& loops() const { return loops_; }
    // The signed area of loop i (positive counter-clockwise); 0 when it does not close.
    double signed_area(size_t i) const;
    // Whether uv lies inside the loops, by the even-odd rule, on any sheet of
    // the periods; also on a band whose loops wrap around a period (which do
    // not close). A face whose loops wrap around both periods holds all uv.
    bool contains(const UV& uv) const;
    // The distance in uv from uv to the nearest loop edge.
    double distance_to_loops(const UV& uv) const;

private:
    capmesh_face_info info_{};
    std::vector<std::vector<UV>> loops_;
    std::vector<char> loop_closed_;
    bool valid_ = true, closed_ = true;
};

}  // namespace capmesh::geom
