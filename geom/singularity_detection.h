// Finding a face's parametric singularities on any kernel (paper §4), with
// zeroth- and first-order evaluations only: degenerate edges come from the
// kernel's topology; a side of the parameter rectangle whose 3D image is a
// point (|dsigma/du| or |dsigma/dv| vanishes along it) is a collapsed side;
// an interior point where |dsigma/du x dsigma/dv| vanishes relative to
// |dsigma/du| |dsigma/dv| elsewhere on the face is a collapsed point. Kernels
// that report singularities (the NURBS kernel) can be compared with this.
#pragma once

#include "geom/kernel_view.h"

#include <vector>

namespace capmesh::geom {

// Same fields as capmesh_singularity (api/capmesh/ext/singularities.h).
std::vector<capmesh_singularity> detect_singularities(const KernelView& k, int face);

}  // namespace capmesh::geom
