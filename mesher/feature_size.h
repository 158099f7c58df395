// Local feature sizes from the model's boundary (paper §2 asks for a size
// field that "relies on 3D information"; this is the part that reads it off
// the topology). Two boundary curves of one face that come closer than the
// target size make a thin feature: a short edge between two long ones, a
// narrow strip, a small hole. Meshed at the global size, such a face can only
// get slivers, so the distance between the curves becomes a size source, and
// gradation grows the size away from it.
#pragma once

#include "gradation.h"
#include "cusps.h"
#include "geom/corner_angles.h"
#include "geom/kernel_view.h"
#include "size_field.h"

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct FeatureSizeStats {
    int sources = 0;        // size sources added
    double smallest = 0;    // the smallest feature found (0 when none)
};

// Adds to `gradation` one source per boundary sample where a face's other
// boundary curves (not sharing a vertex with this one) come closer than the
// local size, and at both ends of every edge shorter than the size. Does
// nothing when gradation is off.
// `corners`: the model's face corners and cusps (measure_corners).
FeatureSizeStats add_feature_sizes(const KernelView& k, const SizeField& sizes, Gradation& gradation,
                                   const ModelCorners& corners);

}  // namespace capmesh::mesher
