// The area of a trimmed face, from the kernel alone: the integral of
// |dS/du x dS/dv| over the face's domain in (u, v), turned by Green's theorem
// into integrals along its loops' pcurves, so that the trimming is exact and
// no point-in-loop test is needed.
#pragma once

#include "geom/kernel_view.h"

#include <optional>

namespace capmesh::geom {

struct FaceArea {
    double area = 0;
    double error = 0;  // a bound on the quadrature's error (large where the surface has creases)
};

// Nothing when the kernel fails an evaluation, or when the loops wrap around
// both periods of the surface (no Green form then closes). `h` sets the
// quadrature's first cut along edges (a size the mesh was made at).
std::optional<FaceArea> face_area(const KernelView& k, int face, double h);

}  // namespace capmesh::geom
