// The hybrid advancing front of paper §3.2 (second part), on a parametric
// mesh that stays valid at every iteration. The front starts on the face's
// boundary; for each front edge (layers from the boundary first) a point is
// placed in 3D to make a well-shaped triangle, projected onto the surface
// with a seed, and the triangle is built in the uv mesh by inserting the point
// (splitting the face that contains it) and recovering its two new edges.
// Existing vertices close to the ideal point are used instead when they make
// a better triangle. Built triangles are frozen behind constrained edges, so
// no later operator touches them. What the front cannot close is left as the
// valid triangles the background mesh already has there.
#pragma once

#include "afront/afront.h"
#include "initial_mesh.h"
#include "surface_ridges.h"

#include <array>
#include <functional>
#include <stdexcept>
#include <vector>

namespace capmesh::mesher {

// What the front tells its caller while it runs, and how it is stopped.
struct FrontWatch {
    std::function<bool()> cancelled;       // polled every kWatchSteps steps; true stops the face (FrontCancelled)
    std::function<void(int)> triangles;    // the triangles built so far, every kWatchSteps steps
    static constexpr long kWatchSteps = 512;
};

class FrontCancelled : public std::runtime_error {
public:
    FrontCancelled() : std::runtime_error("cancelled") {}
};

struct FrontStats {
    int triangles = 0;     // built by the front
    int new_points = 0;    // points it placed
    int reused = 0;        // existing vertices it used instead
    int postponed = 0;     // edges that had to wait
    int leftovers = 0;     // background triangles kept where the front gave up
    long searches = 0;     // queries for the vertices near an ideal point
    long visited = 0;      // vertices those queries looked at (bounded per query whatever the sizes)
    int ridge_edges = 0;   // mesh edges kept along the face's ridges
    std::vector<SingularLayers> singular;  // one per collapsed side, when layering is on
};

// `fm` holds the constrained triangulation of the face's boundary (no
// interior vertices needed). On return it holds the front's mesh, with only
// the face boundary constrained.
// With layering on, the layers of §4.2 are built at each collapsed side of
// the boundary first, and the front starts from their outer stripes. The
// chains `find_ridges` returns (surface_ridges.h) then become constrained
// edges, fronts on both their sides, and stay constrained for the
// optimizer. It is not called on a face with a collapsed side that got no
// layers (layering off, or failed there): a ridge's mesh edges end where
// detection stops, a size or two from the singular point, and without the
// layers the front's fan would have to close round that free end.
// `check_every_step` runs the mesh checker after the layers and after every
// front step (CheckFailure at the first invalid mesh): the paper's promise,
// tested; quadratic, so for tests only.
FrontStats advance_front(const KernelView& k, FaceMesh& fm, const SizeField& sizes, const Gradation& gradation,
                         FrontOrder order = FrontOrder::layers, const LayerOptions& layers = {},
                         const std::function<std::vector<RidgeChain>()>& find_ridges = {}, bool check_every_step = false,
                         const FrontWatch& watch = {});

}  // namespace capmesh::mesher
