// The edges' meshes, made conforming with every face's parametric plane
// before any face is built. Two boundary curves of a face closer than the
// sagitta of their chords (a sliver face between two arcs, a fillet running
// out beside its neighbour) unfold into a uv polygon that crosses itself,
// and no triangulation of the face keeps both chords. The crossing chords
// are split at their curves' middles, on the edge, so that every face using
// the edge gets the node, until no face's boundary crosses itself.
#pragma once

#include "edge_discretization.h"
#include "face_boundary.h"
#include "gradation.h"

#include <optional>
#include <string>
#include <vector>

namespace capmesh::mesher {

struct UntangleStats {
    int split = 0;          // edge segments split
    int still_crossed = 0;  // faces whose boundary still crosses itself after the last round
};

// Every face's loops as the edges end (face_boundary.h), unfolded once per
// state of its edges: the faces are meshed from these.
struct UnfoldedFaces {
    std::vector<std::optional<FaceLoops>> loops;  // per face; empty where it could not be unfolded
    std::vector<std::string> error;               // per face: why not ("" on a face whose edge failed)
    UntangleStats stats;
};

// Unfolds every face and splits crossing boundary chords (at most
// kUntangleRounds rounds), unfolding again the faces of the split edges;
// new nodes go to `nodes` and, with their segments' lengths as sizes, to
// `gradation`. Deterministic: faces and edges in index order.
UnfoldedFaces untangle_face_boundaries(const KernelView& k, std::vector<EdgeMesh>& edges, NodeTable& nodes,
                                       Gradation& gradation, double h_min);

}  // namespace capmesh::mesher
