// The model's edges as the measure of a mesh asks about them: which edges
// pass near a point, and exactly how near (the kernel's projection, seeded
// from a polyline of samples kept in a grid), which faces use each edge, and
// points along each.
#pragma once

#include "geom/kernel_view.h"
#include "geom/segment_grid.h"

#include <vector>

namespace capmesh::geom {

class ModelEdges {
public:
    // Samples every non-degenerate edge about `spacing` apart along its length.
    ModelEdges(const KernelView& k, double spacing);

    struct Sample {
        P3 p;
        double t;
    };
    struct Near {
        int edge;
        double distance;  // exact: the kernel's projection (the polyline's where that fails)
        double t;
    };

    // Every edge passing within r of p, nearest first.
    std::vector<Near> near(const P3& p, double r) const;
    // The nearest edge within r that `accept(edge)` takes, or edge -1.
    template <class Accept>
    Near nearest(const P3& p, double r, Accept&& accept) const {
        for (const Near& n : near(p, r))
            if (accept(n.edge)) return n;
        return {-1, 0, 0};
    }

    int edge_count() const { return static_cast<int>(edges_.size()); }
    const std::vector<Sample>& samples(int edge) const { return edges_[static_cast<size_t>(edge)].samples; }
    const std::vector<int>& faces(int edge) const { return edges_[static_cast<size_t>(edge)].faces; }
    // Used twice by `face` (a seam), so no boundary of that face's mesh.
    bool seam_of(int edge, int face) const;
    bool degenerate(int edge) const { return edges_[static_cast<size_t>(edge)].degenerate; }
    double tolerance(int edge) const { return edges_[static_cast<size_t>(edge)].tolerance; }
    const std::vector<int>& vertices(int edge) const { return edges_[static_cast<size_t>(edge)].vertices; }
    // The foot of p on one edge, its projection seeded at t (distance
    // infinite when the kernel fails it).
    Near foot(int edge, const P3& p, double seed_t) const;
    // How far the piece of the edge between t0 and t1 strays from its chord
    // (on a closed edge, the shorter way round): what a mesh edge joining
    // those two points of the curve may deviate from it.
    double piece_sagitta(int edge, double t0, double t1) const;
    // On a closed edge, [t0, t1] as the shorter way round, as one or two
    // intervals inside the edge's range.
    std::vector<std::pair<double, double>> piece(int edge, double t0, double t1) const;
    const capmesh_edge_info& info(int edge) const { return edges_[static_cast<size_t>(edge)].info; }

private:
    struct Edge {
        std::vector<Sample> samples;
        std::vector<int> faces, seam_faces, vertices;
        bool degenerate = false;
        double tolerance = 0;
        capmesh_edge_info info{};
    };
    struct Piece {
        int edge;
        double t0, t1;
        double deviation;  // how far the curve strays from this chord of the polyline
    };
    const KernelView& k_;
    std::vector<Edge> edges_;
    std::vector<Piece> pieces_;  // by segment index of the grid
    double max_deviation_ = 0;
    SegmentGrid grid_;
};

}  // namespace capmesh::geom
